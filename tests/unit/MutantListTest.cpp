/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The mutant list stays usable as the code moves: every mutant names a file that exists and text that
 * occurs in it exactly once, so tests/mutation/run.py (not run in CI: it takes tens of minutes) can
 * apply each one. The rules are the runner's own (validate() in run.py).
 */
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Mutant
{
    std::map<std::string, std::string> fields;
    int line = 0;
};

std::string trim(const std::string& s)
{
    const std::size_t begin = s.find_first_not_of(" \t");
    if (begin == std::string::npos) return std::string();
    return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

std::vector<Mutant> readMutants(const std::string& path, std::vector<std::string>& errors)
{
    std::vector<Mutant> mutants;
    std::ifstream in(path);
    if (!in) errors.push_back("cannot read " + path);
    std::string line;
    int number = 0;
    while (std::getline(in, line))
    {
        ++number;
        const std::string stripped = trim(line);
        if (stripped.empty() || stripped[0] == '#') continue;
        const std::size_t colon = line.find(':');
        const std::string key = colon == std::string::npos ? std::string() : trim(line.substr(0, colon));
        if (key != "id" && key != "file" && key != "find" && key != "replace" && key != "why")
        {
            errors.push_back("line " + std::to_string(number) + ": not a key: " + line);
            continue;
        }
        if (key == "id")
        {
            mutants.push_back(Mutant());
            mutants.back().line = number;
        }
        else if (mutants.empty())
        {
            errors.push_back("line " + std::to_string(number) + ": " + key + " before the first id");
            continue;
        }
        mutants.back().fields[key] = trim(line.substr(colon + 1));
    }
    return mutants;
}

std::size_t occurrences(const std::string& text, const std::string& part)
{
    std::size_t count = 0;
    for (std::size_t at = text.find(part); !part.empty() && at != std::string::npos; at = text.find(part, at + 1))
        ++count;
    return count;
}

} // namespace

TEST_CASE("every mutant names a file and text that occurs in it exactly once", "[mutation]")
{
    std::vector<std::string> errors;
    const std::vector<Mutant> mutants =
        readMutants(std::string(OSGSHADERFX_SOURCE_DIR) + "/tests/mutation/mutants.txt", errors);
    std::set<std::string> ids, files;
    for (const Mutant& m : mutants)
    {
        auto field = [&](const char* key) {
            auto it = m.fields.find(key);
            return it == m.fields.end() ? std::string() : it->second;
        };
        const std::string id = field("id"), file = field("file"), find = field("find");
        const std::string where = "mutant '" + id + "' (line " + std::to_string(m.line) + ")";
        if (id.empty() || file.empty() || find.empty() || !m.fields.count("replace"))
        {
            errors.push_back(where + ": needs id, file, find and replace");
            continue;
        }
        if (!ids.insert(id).second) errors.push_back(where + ": id used twice");
        if (field("replace") == find) errors.push_back(where + ": replace equals find");
        std::ifstream in(std::string(OSGSHADERFX_SOURCE_DIR) + "/" + file, std::ios::binary);
        if (!in)
        {
            errors.push_back(where + ": no file " + file);
            continue;
        }
        std::stringstream text;
        text << in.rdbuf();
        const std::size_t n = occurrences(text.str(), find);
        if (n != 1) errors.push_back(where + ": its text occurs " + std::to_string(n) + " times in " + file);
        files.insert(file);
    }
    for (const std::string& e : errors) UNSCOPED_INFO(e);
    CHECK(errors.empty());
    // The floor, and mutants in each part: shaders, library, serializers and test support.
    CHECK(mutants.size() >= 40);
    for (const char* part :
         {"shaders/", "include/osgShaderFX/", "src/osgShaderFX/", "src/osgPlugins/serializers/", "tests/support/"})
    {
        INFO(part);
        bool found = false;
        for (const std::string& f : files) found = found || f.rfind(part, 0) == 0;
        CHECK(found);
    }
}
