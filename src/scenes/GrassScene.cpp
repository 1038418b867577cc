/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassScene.h"

namespace osgShaderFX {
namespace scenes {

osg::ref_ptr<GrassField> createGrassScene(unsigned int count, osg::Node* ground)
{
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setName("GrassScene");
    field->setCount(count);
    field->setSeed(1);
    if (ground) field->setGroundNode(ground);
    return field;
}

} // namespace scenes
} // namespace osgShaderFX
