/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AnisotropicTestScene.h"

#include "DiffuseSphere.h"

#include <osg/Geode>
#include <osg/LightSource>

namespace osgShaderFX {
namespace test {

DirectionalLight referenceLight(const glm::dvec3& direction)
{
    return DirectionalLight{glm::normalize(direction), glm::dvec3(0.9, 0.85, 0.8), glm::dvec3(1.0)};
}

osg::Light* addDirectionalLight(osg::Group& root, unsigned int number, const DirectionalLight& l)
{
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    osg::Light* light = source->getLight();
    light->setLightNum(int(number));
    light->setPosition(osg::Vec4(l.direction.x, l.direction.y, l.direction.z, 0.0f));
    light->setDiffuse(osg::Vec4(l.diffuse.r, l.diffuse.g, l.diffuse.b, 1.0f));
    light->setSpecular(osg::Vec4(l.specular.r, l.specular.g, l.specular.b, 1.0f));
    light->setAmbient(osg::Vec4(0, 0, 0, 1));
    root.insertChild(0, source.get());
    return light;
}

ReferenceScene createReferenceScene(AnisotropicEffect::Evaluation evaluation, osg::Geometry* geometry,
                                    const DirectionalLight& l)
{
    ReferenceScene s;
    s.root = new osg::Group;
    osg::Light* light = addDirectionalLight(*s.root, 0, l);

    s.effect = new AnisotropicEffect;
    s.effect->setEvaluation(evaluation);
    s.effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
    s.effect->addLight(light);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry ? geometry : scenes::createSphereGeometry(osg::Vec3(), 1.0f, 128, 64).get());
    s.effect->addChild(geode.get());
    s.root->addChild(s.effect.get());
    return s;
}

} // namespace test
} // namespace osgShaderFX
