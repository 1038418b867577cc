/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AnisotropicScene.h"

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

namespace osgShaderFX {
namespace scenes {

osg::ref_ptr<AnisotropicEffect> createOrnament(AnisotropicEffect::Evaluation evaluation, float radius,
                                               unsigned int segments)
{
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setEvaluation(evaluation);
    // A ShapeDrawable: its .osgt form is the shape alone, and its texture
    // coordinates give the effect tangents along the parallels at load.
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(segments / 20.0f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), radius), hints.get()));
    effect->addChild(geode.get());
    return effect;
}

osg::ref_ptr<osg::Group> createAnisotropicScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("AnisotropicScene");
    const AnisotropicEffect::Evaluation evaluations[] = {
        AnisotropicEffect::PER_VERTEX, AnisotropicEffect::LOOKUP_TEXTURE, AnisotropicEffect::ANALYTIC};
    const char* names[] = {"per-vertex", "lookup-texture", "analytic"};
    for (int i = 0; i < 3; ++i)
    {
        osg::ref_ptr<osg::MatrixTransform> transform =
            new osg::MatrixTransform(osg::Matrix::translate((i - 1) * 2.4, 0, 0));
        osg::ref_ptr<AnisotropicEffect> ornament = createOrnament(evaluations[i]);
        ornament->setName(names[i]);
        transform->addChild(ornament.get());
        root->addChild(transform.get());
    }
    return root;
}

} // namespace scenes
} // namespace osgShaderFX
