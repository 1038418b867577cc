/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The replay tools' main, for every harness in this folder: each file given is read whole and passed to
 * the harness's LLVMFuzzerTestOneInput once; each must come back without a crash or a hang. The harness
 * adds what it counted (fuzzReplaySummary) to the one line printed.
 */
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

/// What the harness counted over the inputs replayed ("" for nothing), e.g. how many loaded a scene.
std::string fuzzReplaySummary();

int main(int argc, char** argv)
{
    int replayed = 0;
    for (int i = 1; i < argc; ++i)
    {
        std::ifstream file(argv[i], std::ios::binary);
        if (!file)
        {
            std::fprintf(stderr, "replay: cannot read %s\n", argv[i]);
            return 1;
        }
        const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++replayed;
    }
    const std::string summary = fuzzReplaySummary();
    std::printf("replay: %d inputs%s%s, no crash\n", replayed, summary.empty() ? "" : ", ", summary.c_str());
    return 0;
}
