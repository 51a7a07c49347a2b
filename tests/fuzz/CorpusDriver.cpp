// The main() of a fuzz harness in the normal (non-libFuzzer) build: runs every file of the
// folders (or files) given through LLVMFuzzerTestOneInput, whole and cut at 1/8, 2/8, ... 7/8 of
// its size (truncated files are the commonest damage). CTest fuzz_corpus_<format> runs it, so a
// crash, an escaped exception or a broken result fails the suite. Exits 1 when no file was found.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const fs::path p(argv[i]);
        if (fs::is_directory(p)) {
            for (const auto& e : fs::recursive_directory_iterator(p))
                if (e.is_regular_file()) files.push_back(e.path());
        } else if (fs::is_regular_file(p)) {
            files.push_back(p);
        }
    }
    std::sort(files.begin(), files.end());
    std::size_t runs = 0;
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        for (int k = 8; k >= 1; --k) {
            // A copy of exactly the bytes passed, so that reading past them is caught by ASan.
            const std::vector<std::uint8_t> part(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() * std::size_t(k) / 8));
            LLVMFuzzerTestOneInput(part.data(), part.size());
            ++runs;
        }
    }
    std::printf("%zu corpus files, %zu inputs run\n", files.size(), runs);
    return files.empty() ? 1 : 0;
}
