/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "MorphGeometryAnimationScene.h"

#include <osg/Material>
#include <osgAnimation/Bone>
#include <osgAnimation/Channel>
#include <osgAnimation/RigGeometry>
#include <osgAnimation/Skeleton>
#include <osgAnimation/UpdateBone>

#include <cmath>

namespace osgShaderFX {
namespace test {

osg::ref_ptr<osg::Geometry> animationSphere(unsigned int rings, unsigned int segments)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array, n = new osg::Vec3Array;
    for (unsigned int r = 0; r <= rings; ++r)
        for (unsigned int s = 0; s <= segments; ++s)
        {
            const double theta = osg::PI * r / rings, phi = 2.0 * osg::PI * s / segments;
            const osg::Vec3 p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            v->push_back(p);
            n->push_back(p);
        }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    for (unsigned int r = 0; r < rings; ++r)
        for (unsigned int s = 0; s < segments; ++s)
        {
            const unsigned int a = r * (segments + 1) + s, b = a + segments + 1;
            for (unsigned int i : {a, b, a + 1, a + 1, b, b + 1}) triangles->push_back(i);
        }
    g->setVertexArray(v.get());
    g->setNormalArray(n.get(), osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(triangles.get());
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.85f, 0.55f, 0.3f, 1.0f));
    material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.2f, 0.15f, 0.1f, 1.0f));
    material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.4f, 0.4f, 0.4f, 1.0f));
    material->setShininess(osg::Material::FRONT_AND_BACK, 24.0f);
    g->getOrCreateStateSet()->setAttributeAndModes(material.get());
    return g;
}

namespace {

// A target shape of the sphere: each coordinate scaled, normals those of the ellipsoid.
osg::ref_ptr<osg::Geometry> scaledShape(const osg::Geometry& sphere, const osg::Vec3& scale, bool relative,
                                        const char* name)
{
    const auto& v = *static_cast<const osg::Vec3Array*>(sphere.getVertexArray());
    const auto& n = *static_cast<const osg::Vec3Array*>(sphere.getNormalArray());
    osg::ref_ptr<osg::Vec3Array> tv = new osg::Vec3Array, tn = new osg::Vec3Array;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        const osg::Vec3 p(v[i].x() * scale.x(), v[i].y() * scale.y(), v[i].z() * scale.z());
        osg::Vec3 normal(v[i].x() / scale.x(), v[i].y() / scale.y(), v[i].z() / scale.z());
        normal.normalize();
        tv->push_back(relative ? p - v[i] : p);
        tn->push_back(relative ? normal - n[i] : normal);
    }
    osg::ref_ptr<osg::Geometry> target = new osg::Geometry;
    target->setName(name);
    target->setVertexArray(tv.get());
    target->setNormalArray(tn.get(), osg::Array::BIND_PER_VERTEX);
    return target;
}

} // namespace

osgAnimation::FloatLinearChannel* floatChannel(const std::string& name, const std::string& target,
                                               std::initializer_list<std::pair<double, float>> keys)
{
    auto* c = new osgAnimation::FloatLinearChannel;
    c->setName(name);
    c->setTargetName(target);
    for (const auto& k : keys)
        c->getOrCreateSampler()->getOrCreateKeyframeContainer()->push_back(
            osgAnimation::FloatKeyframe(k.first, k.second));
    return c;
}

osgAnimation::FloatKeyframeContainer& channelKeys(AnimationMorphScene& scene, unsigned int i)
{
    return *static_cast<osgAnimation::FloatLinearChannel*>(scene.animation->getChannels().at(i).get())
                ->getOrCreateSampler()
                ->getOrCreateKeyframeContainer();
}

double keyedWeight(unsigned int target, double t)
{
    double local = t > 2.0 ? std::fmod(t, 2.0) : t;
    if (target == 0) return local <= 1.0 ? local : 2.0 - local;
    return 0.1 + 0.3 * local;
}

AnimationMorphScene animationMorphScene(osgAnimation::MorphGeometry::Method method, bool rig)
{
    AnimationMorphScene scene;
    osg::ref_ptr<osg::Geometry> sphere = animationSphere(24, 48);
    const bool relative = method == osgAnimation::MorphGeometry::RELATIVE;
    scene.morph = new osgAnimation::MorphGeometry(*sphere);
    scene.morph->setName("sphere");
    scene.morph->setMethod(method);
    scene.morph->addMorphTarget(scaledShape(*sphere, osg::Vec3(1.6f, 1.0f, 1.0f), relative, "stretch").get(), 0.0f);
    scene.morph->addMorphTarget(scaledShape(*sphere, osg::Vec3(1.0f, 1.0f, 0.45f), relative, "squash").get(), 0.0f);

    scene.geode = new osg::Geode;
    auto* update = new osgAnimation::UpdateMorph("MorphCallback");
    update->addTarget("MorphCallback");
    scene.geode->addUpdateCallback(update);

    scene.root = new osg::Group;
    if (rig)
    {
        osg::ref_ptr<osgAnimation::Skeleton> skeleton = new osgAnimation::Skeleton;
        skeleton->setDefaultUpdateCallback();
        osg::ref_ptr<osgAnimation::Bone> bone = new osgAnimation::Bone("bone0");
        bone->setDefaultUpdateCallback();
        skeleton->addChild(bone.get());
        osg::ref_ptr<osgAnimation::RigGeometry> skinned = new osgAnimation::RigGeometry;
        skinned->setName("skinned sphere");
        skinned->setSourceGeometry(scene.morph.get());
        osg::ref_ptr<osgAnimation::VertexInfluenceMap> influences = new osgAnimation::VertexInfluenceMap;
        osgAnimation::VertexInfluence& all = (*influences)["bone0"];
        all.setName("bone0");
        for (unsigned int i = 0; i < sphere->getVertexArray()->getNumElements(); ++i) all.push_back({i, 1.0f});
        skinned->setInfluenceMap(influences.get());
        scene.geode->addDrawable(skinned.get());
        skeleton->addChild(scene.geode.get());
        scene.root->addChild(skeleton.get());
    }
    else
    {
        scene.geode->addDrawable(scene.morph.get());
        scene.root->addChild(scene.geode.get());
    }

    scene.animation = new osgAnimation::Animation;
    scene.animation->setName("breathe");
    scene.animation->addChannel(floatChannel("0", "MorphCallback", {{0.0, 0.0f}, {1.0, 1.0f}, {2.0, 0.0f}}));
    scene.animation->addChannel(floatChannel("1", "MorphCallback", {{0.0, 0.1f}, {2.0, 0.7f}}));
    scene.animation->computeDuration();
    scene.animation->setPlayMode(osgAnimation::Animation::LOOP);
    scene.manager = new osgAnimation::BasicAnimationManager;
    scene.manager->registerAnimation(scene.animation.get());
    scene.manager->playAnimation(scene.animation.get());
    scene.root->setUpdateCallback(scene.manager.get());
    return scene;
}

osg::ref_ptr<osg::Group> playedUnder(osg::Node* child, osgAnimation::Animation* animation,
                                     osgAnimation::Animation::PlayMode mode)
{
    animation->setPlayMode(mode);
    osg::ref_ptr<osgAnimation::BasicAnimationManager> manager = new osgAnimation::BasicAnimationManager;
    manager->registerAnimation(animation);
    manager->playAnimation(animation);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(child);
    root->setUpdateCallback(manager.get());
    return root;
}

} // namespace test
} // namespace osgShaderFX
