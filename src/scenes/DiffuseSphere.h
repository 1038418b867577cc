/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The harness's reference scene: a sphere lit by a trivial per-fragment
 * Lambert program loaded through osgShaderFX::loadShader(). It proves the
 * pipeline (embedding, prelude, both GL modes, offscreen capture) before any
 * effect stands on it, and the render tests probe it against a CPU reference.
 */
#ifndef OSGSHADERFX_SCENES_DIFFUSESPHERE_H
#define OSGSHADERFX_SCENES_DIFFUSESPHERE_H 1

#include <osg/Geometry>
#include <osg/Node>
#include <osg/Vec3>
#include <osg/Vec4>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

struct DiffuseSphereParameters
{
    osg::Vec3 center = osg::Vec3(0.0f, 0.0f, 0.0f);
    float radius = 1.0f;
    /// Longitude segments and latitude rings of the mesh.
    unsigned int segments = 128;
    unsigned int rings = 64;
    /// World-space direction towards the light; need not be unit length.
    osg::Vec3 lightDirection = osg::Vec3(-0.4f, -0.8f, 0.6f);
    osg::Vec4 ambient = osg::Vec4(0.08f, 0.08f, 0.1f, 1.0f);
    osg::Vec4 diffuse = osg::Vec4(0.85f, 0.55f, 0.25f, 1.0f);
};

/// A UV sphere with per-vertex normals (VBOs, indexed triangles).
osg::ref_ptr<osg::Geometry> createSphereGeometry(const osg::Vec3& center, float radius, unsigned int segments,
                                                 unsigned int rings);

/// The sphere in a Geode whose StateSet carries the Lambert program and its
/// uniforms `sfx_lightDirection`, `sfx_ambient`, `sfx_diffuse`.
osg::ref_ptr<osg::Node> createDiffuseSphere(const DiffuseSphereParameters& parameters = DiffuseSphereParameters());

} // namespace scenes
} // namespace osgShaderFX

#endif
