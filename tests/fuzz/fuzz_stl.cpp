// libFuzzer harness of io::formats::parseStl (issue 18 part 2); corpus in tests/fuzz/corpus/stl.
#include "FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pedis::fuzz::run(pedis::io::formats::parseStl, data, size);
}
