#include "core/Version.h"

#ifndef EUROSIM_VERSION
#define EUROSIM_VERSION "0.0.0"
#endif

namespace eurosim {
const char* version_string() { return EUROSIM_VERSION; }
}  // namespace eurosim
