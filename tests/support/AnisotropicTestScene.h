/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_ANISOTROPICTESTSCENE_H
#define OSGSHADERFX_TESTS_ANISOTROPICTESTSCENE_H 1

#include "AnisotropicReference.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <osg/Geometry>
#include <osg/Group>

namespace osgShaderFX {
namespace test {

/// The light of the reference scene: light 0, directional.
DirectionalLight referenceLight(const glm::dvec3& direction = glm::normalize(glm::dvec3(-0.5, -0.7, 0.5)));

/// A LightSource for light `number` shining from `light.direction`, added first under `root`.
osg::Light* addDirectionalLight(osg::Group& root, unsigned int number, const DirectionalLight& light);

struct ReferenceScene
{
    osg::ref_ptr<osg::Group> root;
    osg::ref_ptr<AnisotropicEffect> effect;
};

/// A unit sphere (the given geometry, or a 128x64 UV sphere) under an effect
/// with procedural tangents around z, lit by `light` as light 0: in
/// compatibility mode through a LightSource, in aliasing mode through the
/// same osg::Light given to the effect. Render it without the headlight.
ReferenceScene createReferenceScene(AnisotropicEffect::Evaluation evaluation, osg::Geometry* geometry = nullptr,
                                    const DirectionalLight& light = referenceLight());

} // namespace test
} // namespace osgShaderFX

#endif
