// libFuzzer harness of io::formats::parsePly (issue 18 part 2); corpus in tests/fuzz/corpus/ply.
#include "FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pedis::fuzz::run(pedis::io::formats::parsePly, data, size);
}
