/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Tables for the report (the `report` target, cmake/osgShaderFXReport.cmake): where the environment
 * variable OSGSHADERFX_REPORT_DIR is set, a table a benchmark or a test prints is also written there as
 * NAME.tsv, a header row and then one row per line, TAB-separated, for the report's Markdown tables and
 * gnuplot plots. Without the variable it does nothing.
 */
#ifndef OSGSHADERFX_TESTS_REPORTTABLE_H
#define OSGSHADERFX_TESTS_REPORTTABLE_H 1

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace test {

class ReportTable
{
public:
    /// Starts NAME.tsv anew (a table is written whole by one run) with its header; `append` adds to it.
    ReportTable(const std::string& name, const std::vector<std::string>& columns, bool append = false)
    {
        const char* dir = std::getenv("OSGSHADERFX_REPORT_DIR");
        if (!dir || !*dir) return;
        const std::string path = std::string(dir) + "/" + name + ".tsv";
        const bool exists = std::ifstream(path).good();
        _out.reset(new std::ofstream(path, append ? std::ios::app : std::ios::trunc));
        if (!append || !exists) row(columns);
    }

    void row(const std::vector<std::string>& cells)
    {
        if (!_out) return;
        for (std::size_t i = 0; i < cells.size(); ++i) *_out << (i ? "\t" : "") << cells[i];
        *_out << "\n";
        _out->flush();
    }

    /// A number as the report shows it: `digits` significant digits.
    static std::string number(double v, int digits = 4)
    {
        char text[48];
        std::snprintf(text, sizeof(text), "%.*g", digits, v);
        return text;
    }

private:
    std::unique_ptr<std::ofstream> _out;
};

} // namespace test
} // namespace osgShaderFX

#endif
