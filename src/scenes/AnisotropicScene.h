/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The thesis's anisotropic scene, improved: three ornaments side by side,
 * lit per vertex (Blinn-Phong table), per pixel from the strand table, and
 * per pixel exactly, under osgviewer's headlight.
 */
#ifndef OSGSHADERFX_SCENES_ANISOTROPICSCENE_H
#define OSGSHADERFX_SCENES_ANISOTROPICSCENE_H 1

#include <osgShaderFX/AnisotropicEffect.h>

#include <osg/Group>
#include <osg/ref_ptr>

namespace osgShaderFX {
namespace scenes {

/// One ornament: an osg::ShapeDrawable sphere (tangents generated from its
/// texture coordinates, so the strands run along the parallels) under an
/// effect; `segments` sets the tessellation (about that many around).
osg::ref_ptr<AnisotropicEffect> createOrnament(AnisotropicEffect::Evaluation evaluation, float radius = 1.0f,
                                               unsigned int segments = 96);

/// Per-vertex, lookup-table and analytic ornaments at x = -2.4, 0, 2.4.
osg::ref_ptr<osg::Group> createAnisotropicScene();

} // namespace scenes
} // namespace osgShaderFX

#endif
