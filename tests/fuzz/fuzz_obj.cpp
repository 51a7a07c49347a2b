// libFuzzer harness of io::formats::parseObj (issue 18 part 2); corpus in tests/fuzz/corpus/obj.
#include "FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pedis::fuzz::run(pedis::io::formats::parseObj, data, size);
}
