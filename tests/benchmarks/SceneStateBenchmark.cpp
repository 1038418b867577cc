/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * What the scene's state above an effect costs per frame, in one run: each effect (and a plain lit
 * osg::Geometry, fixed function, for what OSG itself pays) drawn alone, under a LINEAR osg::Fog, and under an
 * osgShadow::ShadowedScene with ViewDependentShadowMap (its default: the cast pass and the receiving state)
 * and a directional light, drawn in turn in one context at 512 x 512; the median over cycles of each frame's
 * ratio to the frame alone.
 *
 *   osgshaderfx_benchmark_scenestate [--quick]
 */
#include "DiffuseSphere.h"
#include "FramesInTurn.h"
#include "MallocThresholds.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <osg/Fog>
#include <osg/Geode>
#include <osg/LightSource>
#include <osg/Material>
#include <osgShadow/ShadowedScene>
#include <osgShadow/ViewDependentShadowMap>

#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace osgShaderFX;

namespace {

osg::ref_ptr<osg::Geode> sphere()
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, 512, 256).get());
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.8f, 0.6f, 0.4f, 1.0f));
    geode->getOrCreateStateSet()->setAttributeAndModes(material.get());
    return geode;
}

osg::ref_ptr<osg::Node> underFog(osg::Node* child)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Fog> fog = new osg::Fog;
    fog->setMode(osg::Fog::LINEAR);
    fog->setStart(2.0f);
    fog->setEnd(12.0f);
    fog->setColor(osg::Vec4(0.5f, 0.6f, 0.7f, 1.0f));
    root->getOrCreateStateSet()->setAttributeAndModes(fog.get());
    root->addChild(child);
    return root;
}

osg::ref_ptr<osg::Node> underShadows(osg::Node* child)
{
    osg::ref_ptr<osgShadow::ShadowedScene> shadowed = new osgShadow::ShadowedScene;
    shadowed->setShadowTechnique(new osgShadow::ViewDependentShadowMap);
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->getLight()->setLightNum(0);
    source->getLight()->setPosition(osg::Vec4(0.4f, -0.3f, 1.0f, 0.0f));
    shadowed->addChild(source.get());
    shadowed->addChild(child);
    return shadowed;
}

} // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    benchmarks::keepMesaBuffersInHeap();
    const unsigned int cycles = quick ? 6 : 20;

    struct Subject
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>()> make;
        offscreen::CameraView view;
    };
    const offscreen::CameraView close = {osg::Vec3d(2.0, -3.5, 1.5), osg::Vec3d(), osg::Vec3d(0, 0, 1)};
    const std::vector<Subject> subjects = {
        {"plain osg::Geometry, fixed function (131k vertices)", [] { return osg::ref_ptr<osg::Node>(sphere()); },
         close},
        {"MorphGeometry, weight 0.5 (131k vertices)",
         [] {
             osg::ref_ptr<osg::Geode> g = sphere();
             osg::Geometry* s = g->getDrawable(0)->asGeometry();
             osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*s, osg::CopyOp::DEEP_COPY_ARRAYS);
             osg::ref_ptr<osg::Vec3Array> target = new osg::Vec3Array;
             for (const osg::Vec3& p : *static_cast<osg::Vec3Array*>(s->getVertexArray()))
                 target->push_back(p * (1.0f + 0.3f * p.z() * p.z()));
             m->addTarget(target.get(), nullptr, MorphGeometry::ABSOLUTE, 0.5f);
             g->setDrawable(0, m.get());
             return osg::ref_ptr<osg::Node>(g);
         },
         close},
        {"AnisotropicEffect, per pixel (262k triangles)",
         [] {
             osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
             e->addChild(sphere().get());
             return osg::ref_ptr<osg::Node>(e);
         },
         close},
        {"GrassField, 30 000 objects",
         [] {
             osg::ref_ptr<GrassField> f = new GrassField;
             f->setAreaMin(osg::Vec2(-6, -6));
             f->setAreaMax(osg::Vec2(6, 6));
             f->setCount(30000);
             return osg::ref_ptr<osg::Node>(f);
         },
         {osg::Vec3d(0.0, -10.0, 5.0), osg::Vec3d(), osg::Vec3d(0, 0, 1)}},
    };

    std::printf("ms per frame at 512x512 (median of %u cycles drawn in turn), ratio to the same scene alone\n", cycles);
    std::printf("%-52s %9s %9s %7s %9s %7s\n", "", "alone", "fog", "ratio", "shadows", "ratio");
    for (const Subject& s : subjects)
    {
        osg::ref_ptr<osg::Node> alone = s.make(), fogged = underFog(s.make().get()),
                                shadowed = underShadows(s.make().get());
        const std::vector<std::vector<double>> ms =
            benchmarks::framesInTurn({alone.get(), fogged.get(), shadowed.get()}, cycles, s.view);
        std::printf("%-52s %9.2f %9.2f %6.3fx %9.2f %6.3fx\n", s.name, benchmarks::median(ms[0]),
                    benchmarks::median(ms[1]), benchmarks::medianRatio(ms[1], ms[0]), benchmarks::median(ms[2]),
                    benchmarks::medianRatio(ms[2], ms[0]));
    }
    return 0;
}
