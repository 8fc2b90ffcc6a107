#include "snookie/version.h"

#include "snookie_revision.h"  // generated at every build by cmake/revision.cmake

namespace snookie {

const char* version() { return kSnookieVersion; }
const char* revision() { return kSnookieRevision; }

}  // namespace snookie
