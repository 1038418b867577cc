/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The thesis's anisotropic scene, improved: three ornaments side by side,
 * lit per vertex (Blinn-Phong table), per pixel from the strand table, and
 * per pixel exactly, under osgviewer's headlight; and beyond the thesis, a tuft of hair cards (HAIR) and a
 * brushed disc (GGX).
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

/// A tuft of hair cards lit by the HAIR model: curved ribbons rising from a ring of roots, their tangents along
/// the strands (vertex attribute 6), a generated shift map (fixed seed) tilting each strand's lobes and masking
/// the secondary one. About 1.6 high, centred on x = y = 0, standing on z = 0.
osg::ref_ptr<AnisotropicEffect> createHairTuft();

/// A brushed metal disc lit by the GGX model: radius 1 in the x-z plane facing -y, tangents circling its axis,
/// the anisotropy rotated a quarter turn, so the highlight stretches across the circular grooves as on a
/// machined disc.
osg::ref_ptr<AnisotropicEffect> createBrushedDisc();

/// The hair tuft (x = -1.4) and the brushed disc (x = 1.4) beside each other.
osg::ref_ptr<osg::Group> createAnisotropicModelsScene();

} // namespace scenes
} // namespace osgShaderFX

#endif
