/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's obstacles as GrassField.h documents them (Obstacle), in double, from the public parameters
 * and the times of the field's updates only: the paths sampled as the header says, the push of each capsule
 * and each stretch of path on a blade's middle, the strongest kept, the bend added to the wind's and
 * clamped. Nothing is shared with GrassFieldYield.cpp or GrassField.vert, which it checks.
 */
#ifndef OSGSHADERFX_TESTS_GRASSYIELDREFERENCE_H
#define OSGSHADERFX_TESTS_GRASSYIELDREFERENCE_H 1

#include <osgShaderFX/GrassField.h>

#include <osg/Vec2d>
#include <osg/Vec3d>

#include <vector>

namespace osgShaderFX {
namespace test {

class GrassYieldReference
{
public:
    explicit GrassYieldReference(const GrassField& field);

    /// One update of the field at simulation time `t` with its obstacles where they are then.
    void update(double t, const std::vector<GrassField::Obstacle>& obstacles);

    struct Push
    {
        double strength = 0.0; ///< the strongest push, 0..1
        osg::Vec2d away;       ///< its direction (unit)
        /// The strongest push of another candidate whose direction differs by more than a degree: where it
        /// comes near `strength`, float rounding may pick either.
        double rival = 0.0;
        double across = 1.0; ///< the horizontal distance from the winning point to the blade's middle
    };
    /// The push on a blade of height h rooted at `root`, after the last update.
    Push push(const osg::Vec3d& root, double height) const;
    /// Its top's offset from the root with the wind's bend vector `wind` (d s, 0 in a still field) added.
    osg::Vec3d topOffset(const osg::Vec3d& root, double height, const osg::Vec2d& wind) const;

private:
    struct Sample
    {
        osg::Vec3d centre;
        double time;
    };
    double _recovery;
    unsigned int _length;
    double _now = 0.0;
    std::vector<GrassField::Obstacle> _obstacles;
    std::vector<std::vector<Sample>> _paths;
};

} // namespace test
} // namespace osgShaderFX

#endif
