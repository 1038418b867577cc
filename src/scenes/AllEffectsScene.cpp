/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AllEffectsScene.h"

#include "AnisotropicScene.h"
#include "GrassScene.h"
#include "MorphScene.h"

#include <osg/MatrixTransform>

namespace osgShaderFX {
namespace scenes {

osg::ref_ptr<osg::Group> createAllEffectsScene(unsigned int grassCount)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::MatrixTransform> grass =
        new osg::MatrixTransform(osg::Matrix::scale(0.15, 0.15, 0.15) * osg::Matrix::translate(0.0, 2.0, -1.2));
    grass->addChild(createGrassScene(grassCount).get());
    root->addChild(grass.get());
    osg::ref_ptr<osg::MatrixTransform> morph = new osg::MatrixTransform(osg::Matrix::translate(-1.6, 0.0, 0.0));
    morph->addChild(createMorphScene().get());
    root->addChild(morph.get());
    osg::ref_ptr<osg::MatrixTransform> ornament = new osg::MatrixTransform(osg::Matrix::translate(1.6, 0.0, 0.0));
    ornament->addChild(createOrnament(AnisotropicEffect::ANALYTIC).get());
    root->addChild(ornament.get());
    return root;
}

} // namespace scenes
} // namespace osgShaderFX
