// Which snookie this is: the release version and the source revision it was built from, as
// `snookie --version` prints them and every summary.json records them.
#pragma once

namespace snookie {

const char* version();  // "MAJOR.MINOR.PATCH"
const char*
revision();  // `git describe --always --dirty` of the source tree; "unknown" outside git

}  // namespace snookie
