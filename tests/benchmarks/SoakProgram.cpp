/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The soak: the three effects (a time-driven morph, a windy grass field, a lit anisotropic ornament,
 * in one scene and one OSMesa context) rendered for many frames while the simulation time runs to
 * 1e7 s, printing resident memory and a checksum of the frame every tenth of the run. Memory must stay
 * flat and every frame finite; the checksums make two runs comparable. Not a test: a program.
 *
 *   osgshaderfx_soak [--frames N] [--end-time S] [--size W]     defaults: 100000, 1e7, 64
 *
 * Prints one line per report: frame, simulation time, resident MiB, the change since the first report,
 * the frame's checksum (FNV-1a of its RGBA bytes) and how many of its pixels are lit. Exits 1 when the
 * resident set grew by more than 16 MiB after the first report, or a frame came out black.
 */
#include "AllEffectsScene.h"
#include "MallocThresholds.h"

#include <offscreen/OffscreenRenderer.h>

#include <osg/GL>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace osgShaderFX;

namespace {

double residentMiB()
{
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

osg::ref_ptr<osg::Group> soakScene()
{
    return scenes::createAllEffectsScene(3000);
}

} // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    unsigned int frames = 100000, size = 64;
    double endTime = 1e7;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        if (std::strcmp(argv[i], "--frames") == 0) frames = unsigned(std::max(10, std::atoi(argv[i + 1])));
        if (std::strcmp(argv[i], "--end-time") == 0) endTime = std::atof(argv[i + 1]);
        if (std::strcmp(argv[i], "--size") == 0) size = unsigned(std::max(16, std::atoi(argv[i + 1])));
    }
    benchmarks::keepMesaBuffersInHeap();
    const unsigned int every = std::max(1u, frames / 10);
    std::printf("soak: %u frames of %ux%u to t = %g s, a report every %u frames\n", frames, size, size, endTime, every);
    std::printf("%10s %14s %12s %10s %18s %8s\n", "frame", "time (s)", "RSS (MiB)", "change", "checksum", "lit");

    offscreen::RenderSettings settings;
    settings.width = settings.height = size;
    settings.warmupFrames = frames - 1;
    settings.frameInterval = endTime / frames;
    settings.time = endTime;
    settings.extraViews.clear();
    double firstRss = -1.0, worstGrowth = 0.0;
    int blackFrames = 0;
    std::vector<unsigned char> pixels(std::size_t(size) * size * 4);
    settings.betweenFrames = [&](unsigned int frame, const std::vector<osg::State*>&) {
        if ((frame + 1) % every != 0 && frame != 0) return;
        glReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        std::uint64_t hash = 1469598103934665603ull;
        int lit = 0;
        for (std::size_t i = 0; i < pixels.size(); ++i) hash = (hash ^ pixels[i]) * 1099511628211ull;
        for (std::size_t i = 0; i < pixels.size(); i += 4)
            if (pixels[i] + pixels[i + 1] + pixels[i + 2] > 12) ++lit;
        const double rss = residentMiB();
        if (firstRss < 0.0) firstRss = rss;
        if (frame != 0) worstGrowth = std::max(worstGrowth, rss - firstRss);
        if (lit == 0) ++blackFrames;
        const double t = std::max(0.0, endTime - (frames - 1 - frame) * settings.frameInterval);
        std::printf("%10u %14.1f %12.1f %+10.2f %18llx %8d\n", frame + 1, t, rss, rss - firstRss,
                    static_cast<unsigned long long>(hash), lit);
    };
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Group> scene = soakScene();
    osg::ref_ptr<osg::Image> last = renderer.render(scene.get(), settings);
    if (!last)
    {
        std::fprintf(stderr, "soak: %s\n", renderer.error().c_str());
        return 2;
    }
    std::printf("soak: resident memory grew by at most %.2f MiB after the first report; %d black frames\n", worstGrowth,
                blackFrames);
    return worstGrowth > 16.0 || blackFrames > 0 ? 1 : 0;
}
