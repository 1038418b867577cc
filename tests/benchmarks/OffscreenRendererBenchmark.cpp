/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Measures what benchmarks::keepMesaBuffersInHeap() buys: frame time of one
 * large draw (by default a 526k-vertex, 1M-triangle sphere at 512x512) under
 * llvmpipe with glibc's malloc thresholds as a process starts, fixed at
 * glibc's initial 128 KiB, and raised; the three alternate in one run so all
 * see the same machine load. Each figure is the median of 20 frames, each
 * timed up to a glFinish().
 *
 *   osgshaderfx_benchmark_offscreen [segments] [rounds]
 */
#include "DiffuseSphere.h"
#include "MallocThresholds.h"

#include <offscreen/OffscreenRenderer.h>

#include <osg/Timer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace osgShaderFX;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Median frame time of 20 frames after 4 that compile programs and fill caches.
double msPerFrame(osg::Node* scene)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = 512;
    settings.warmupFrames = 23;
    offscreen::OffscreenRenderer renderer;
    if (!renderer.render(scene, settings))
    {
        std::fprintf(stderr, "render failed: %s\n", renderer.error().c_str());
        std::exit(1);
    }
    const std::vector<double>& frames = renderer.frameSeconds();
    return median(std::vector<double>(frames.begin() + 4, frames.end())) * 1000.0;
}

enum class Mode
{
    Untouched, ///< glibc as a process starts: dynamic mmap threshold
    Fixed,     ///< mallopt to glibc's initial 128 KiB (dynamic adjustment off)
    Raised     ///< benchmarks::keepMesaBuffersInHeap()
};

const char* modeName(Mode mode)
{
    return mode == Mode::Untouched ? "untouched" : mode == Mode::Fixed ? "fixed 128 KiB" : "raised";
}

// Each measurement runs in a child forked before any rendering, so every mode
// starts from the same pristine heap and one mode's mallopt cannot leak into
// the next.
double measureInChild(osg::Node* scene, Mode mode)
{
    int fds[2];
    if (pipe(fds) != 0) std::exit(1);
    const pid_t pid = fork();
    if (pid == 0)
    {
        close(fds[0]);
        if (mode == Mode::Fixed) benchmarks::restoreDefaultMallocThresholds();
        if (mode == Mode::Raised) benchmarks::keepMesaBuffersInHeap();
        const double ms = msPerFrame(scene);
        const ssize_t written = write(fds[1], &ms, sizeof(ms));
        _exit(written == sizeof(ms) ? 0 : 1);
    }
    close(fds[1]);
    double ms = -1.0;
    const ssize_t got = read(fds[0], &ms, sizeof(ms));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (got != sizeof(ms) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) std::exit(1);
    return ms;
}

} // namespace

int main(int argc, char** argv)
{
    const unsigned int segments = argc > 1 ? static_cast<unsigned int>(std::max(3, std::atoi(argv[1]))) : 1024;
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    scenes::DiffuseSphereParameters parameters;
    parameters.segments = segments;
    parameters.rings = segments / 2;
    osg::ref_ptr<osg::Node> scene = scenes::createDiffuseSphere(parameters);
    std::printf("one draw of %u vertices, %u triangles, 512x512, %d rounds\n", (segments + 1) * (segments / 2 + 1),
                segments * (segments / 2) * 2, rounds);

    const Mode modes[] = {Mode::Untouched, Mode::Fixed, Mode::Raised};
    std::vector<double> results[3];
    for (int round = 0; round < rounds; ++round)
    {
        std::printf("round %d:", round + 1);
        for (int m = 0; m < 3; ++m)
        {
            results[m].push_back(measureInChild(scene.get(), modes[m]));
            std::printf("  %s %.1f ms/frame", modeName(modes[m]), results[m].back());
        }
        std::printf("\n");
    }
    const double untouched = median(results[0]), fixed = median(results[1]), raised = median(results[2]);
    std::printf("median ms/frame: untouched %.1f, fixed 128 KiB %.1f, raised %.1f\n", untouched, fixed, raised);
    std::printf("speed-up of raised thresholds: %.2fx over untouched glibc, %.2fx over fixed 128 KiB\n",
                untouched / raised, fixed / raised);
    return 0;
}
