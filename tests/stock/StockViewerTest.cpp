/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Debian's own osgviewer on every example scene, in a real window on Xvfb, from its home position, as a
 * user opens the files: the window is captured (capture-osgviewer.sh) and checked for the effect, not the
 * clear colour, and for the effect's own colours. Exits 77 (CTest's skip, shown as "Skipped") with the
 * reason where Xvfb or a tool it needs is missing; it never passes without having looked.
 *
 *   osgshaderfx_stock_viewer_test OSGVIEWER CAPTURE_SCRIPT EXAMPLE_DIR OUTPUT_DIR
 */
#include <osg/Image>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Shares
{
    double clear = 0.0; ///< osgviewer's clear colour (0.2, 0.2, 0.4)
    double red = 0.0;   ///< the ornaments' dark red: r well above g and b
    double white = 0.0; ///< highlights: every channel above 0.85
    double green = 0.0; ///< grass: g above r and b
    double tan = 0.0;   ///< the morph's material (0.85, 0.75, 0.55) lit: r > g > b, r - b > 0.1
};

Shares measure(const osg::Image& image)
{
    Shares s;
    const double n = double(image.s()) * image.t();
    for (int y = 0; y < image.t(); ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4 c = image.getColor(x, y);
            const float r = c.r(), g = c.g(), b = c.b();
            s.clear += (std::abs(r - 0.2f) < 0.015f && std::abs(g - 0.2f) < 0.015f && std::abs(b - 0.4f) < 0.015f) / n;
            s.red += (r > 0.2f && r > 2.0f * g && r > 2.0f * b) / n;
            s.white += (r > 0.85f && g > 0.85f && b > 0.85f) / n;
            s.green += (g > r + 0.05f && g > b + 0.05f) / n;
            s.tan += (r > g && g > b && r > 0.3f && r - b > 0.1f) / n;
        }
    return s;
}

struct Example
{
    const char* file;
    const char* expectation;
    std::function<bool(const Shares&)> check;
};

} // namespace

int main(int argc, char** argv)
{
    if (argc != 5)
    {
        std::cerr << "usage: osgshaderfx_stock_viewer_test OSGVIEWER CAPTURE_SCRIPT EXAMPLE_DIR OUTPUT_DIR\n";
        return 2;
    }
    const std::string viewer = argv[1], script = argv[2], examples = argv[3], output = argv[4];
    for (const char* tool : {"xvfb-run", "Xvfb", "xwd", "convert"})
        if (std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) != 0)
        {
            std::cout << "SKIPPED: " << tool
                      << " is not installed (Debian packages xvfb, xauth, x11-apps, imagemagick; .ci/install-deps)"
                      << std::endl;
            return 77;
        }
    if (viewer.empty() || !osgDB::fileExists(viewer))
    {
        std::cout << "FAILED: Debian's osgviewer (package openscenegraph) was not found" << std::endl;
        return 1;
    }
    osgDB::makeDirectory(output);

    // Measured on Mesa llvmpipe at 512 x 512, from osgviewer's home position: anisotropic 0.87 clear,
    // 0.107 red, 0.0039 white; grass 0.81 clear, 0.155 green (edge-on before the file was tilted: 0.99
    // clear, 0.010 green); morph 0.71 clear, 0.28 tan; showcase 0.79 clear, 0.166 green, 0.021 tan (the gold).
    const std::vector<Example> scenes = {
        {"anisotropic.osgt", "three red ornaments with white strand highlights",
         [](const Shares& s) { return s.clear < 0.95 && s.red > 0.05 && s.white > 0.001; }},
        {"grass.osgt", "a field of grass, seen from above its plane",
         [](const Shares& s) { return s.clear < 0.95 && s.green > 0.08; }},
        {"morph.osgt", "the tan morphing shape", [](const Shares& s) { return s.clear < 0.9 && s.tan > 0.15; }},
        {"showcase.osgt", "grass on a terrain with gold ornaments",
         [](const Shares& s) { return s.clear < 0.95 && s.green > 0.05 && s.tan > 0.005; }},
    };
    int failures = 0;
    for (const Example& e : scenes)
    {
        const std::string png = output + "/osgviewer-" + osgDB::getStrippedName(e.file) + ".png";
        const std::string command = "'" + script + "' '" + viewer + "' '" + examples + "/" + e.file + "' '" + png + "'";
        const int status = std::system(command.c_str());
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        if (code == 77)
        {
            std::cout << "SKIPPED: Xvfb cannot start on this machine; osgviewer was not tried" << std::endl;
            return 77;
        }
        osg::ref_ptr<osg::Image> image = code == 0 ? osgDB::readRefImageFile(png) : nullptr;
        if (!image.valid() || image->s() != 512 || image->t() != 512)
        {
            std::cout << "FAILED: " << e.file << ": no 512x512 capture of osgviewer's window (status " << code << ")"
                      << std::endl;
            ++failures;
            continue;
        }
        const Shares s = measure(*image);
        const bool passed = e.check(s);
        std::cout << (passed ? "passed: " : "FAILED: ") << e.file << " (" << e.expectation << "): clear " << s.clear
                  << ", red " << s.red << ", white " << s.white << ", green " << s.green << ", tan " << s.tan << "; "
                  << png << std::endl;
        failures += !passed;
    }
    return failures == 0 ? 0 : 1;
}
