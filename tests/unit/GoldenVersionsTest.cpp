/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * No golden is rewritten without a recorded reason: every PNG under tests/golden/ must have its SHA-256
 * listed in tests/golden/VERSIONS.md under its own name, with the date, the Mesa and OSG it was made
 * with and why it changed. OSGSHADERFX_UPDATE_GOLDEN=1 rewrites a golden; this test then fails until
 * the new version has its row.
 */
#include "Sha256.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

using osgShaderFX::test::sha256;
using osgShaderFX::test::sha256OfFile;

TEST_CASE("SHA-256 gives the FIPS 180-2 test vectors", "[golden-versions]")
{
    CHECK(sha256("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // Two blocks: the padding spills into a second one.
    CHECK(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("every golden's SHA-256 is listed in VERSIONS.md with its reason", "[golden-versions]")
{
    const std::string folder = OSGSHADERFX_GOLDEN_DIR;
    // Rows of the versions table: | `Name/file.png` | `<64 hex>` | date | made with | why |
    std::ifstream in(folder + "/VERSIONS.md");
    REQUIRE(in.good());
    const std::regex row(R"(^\| `([^`]+\.png)` \| `([0-9a-f]{64})` \| (\d{4}-\d{2}-\d{2}) \|([^|]+)\|([^|]+)\|\s*$)");
    std::map<std::string, std::set<std::string>> listed;
    std::string line;
    while (std::getline(in, line))
    {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        // A version without a reason or the software it was made with does not count.
        if (m[4].str().find_first_not_of(" ") == std::string::npos || m[5].str().size() < 12) continue;
        listed[m[1]].insert(m[2]);
    }
    unsigned int goldens = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    {
        if (entry.path().extension() != ".png") continue;
        const std::string name = std::filesystem::relative(entry.path(), folder).generic_string();
        const std::string hash = sha256OfFile(entry.path().string());
        INFO(name << " has SHA-256 " << hash << ": add a row for it to tests/golden/VERSIONS.md (date, Mesa and "
                  << "OSG, why it changed) once you have reviewed it");
        CHECK(listed[name].count(hash) == 1);
        ++goldens;
    }
    CHECK(goldens >= 4);
}
