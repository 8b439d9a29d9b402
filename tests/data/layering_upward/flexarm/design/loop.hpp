// The target of the upward edge.
#pragma once
