/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgUtil::Optimizer on scenes where its passes act: each effect under a STATIC transform, a morph beside a
 * plain geometry that shares its state in one Geode, an AnisotropicEffect's children with generated tangents.
 * One row per pass of ALL_OPTIMIZATIONS, then the default set osgconv and osgviewer run and the whole set:
 * the frame after the pass against the frame before it, and every effect still in the graph as its class.
 * Both GL modes.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "MorphScene.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osgUtil/Optimizer>

#include <string>

using namespace osgShaderFX;
using offscreen::GLMode;
using Opt = osgUtil::Optimizer;

namespace {

osg::ref_ptr<osg::MatrixTransform> staticTransform(const osg::Matrix& m)
{
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(m);
    t->setDataVariance(osg::Object::STATIC);
    return t;
}

// `g` (GL_TRIANGLES by DrawElements) as the same triangles by DrawArrays: each vertex once per corner, which
// INDEX_MESH and TRISTRIP_GEOMETRY merge and reorder.
osg::ref_ptr<osg::Geometry> unindexed(const osg::Geometry& g)
{
    const osg::Vec3Array& v = *static_cast<const osg::Vec3Array*>(g.getVertexArray());
    const osg::Vec3Array& n = *static_cast<const osg::Vec3Array*>(g.getNormalArray());
    const osg::DrawElementsUInt& triangles = *static_cast<const osg::DrawElementsUInt*>(g.getPrimitiveSet(0));
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array, normals = new osg::Vec3Array;
    for (unsigned int i : triangles) vertices->push_back(v[i]), normals->push_back(n[i]);
    osg::ref_ptr<osg::Geometry> out = new osg::Geometry;
    out->setVertexArray(vertices.get());
    out->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    out->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, int(vertices->size())));
    return out;
}

// The scene, built afresh for each pass (the optimizer rewrites it in place).
osg::ref_ptr<osg::Group> optimizerScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    // Fixed function lights the plain sphere with the scaled transform's shortened normals, and with unit
    // ones once the pass has flattened it: normalised either way, so that the frames compare the effects.
    root->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    osg::ref_ptr<osg::Light> headlight = test::osgViewerHeadlight();

    // A morph half-way to a shape of its own, beside a plain sphere of the same layout and state.
    osg::ref_ptr<osg::MatrixTransform> left =
        staticTransform(osg::Matrix::scale(0.8, 0.8, 0.8) * osg::Matrix::rotate(osg::DegreesToRadians(30.0), 0, 0, 1) *
                        osg::Matrix::translate(-2.3, 0.0, 0.3));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.6f, 0.3f, 1.0f));
    geode->getOrCreateStateSet()->setAttributeAndModes(material.get());
    osg::ref_ptr<osg::Geometry> sphere = unindexed(*scenes::createSphereGeometry(osg::Vec3(), 0.7f, 24, 12));
    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ALL);
    osg::ref_ptr<osg::Vec3Array> target = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere->getVertexArray()))
        target->push_back(osg::Vec3(p.x() * 1.6f, p.y() * 0.6f, p.z() + 0.4f * p.x()));
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    for (const osg::Vec3& n : *static_cast<const osg::Vec3Array*>(sphere->getNormalArray()))
    {
        osg::Vec3 tilted = n + osg::Vec3(0.5f, 0.0f, 0.3f);
        tilted.normalize();
        normals->push_back(tilted);
    }
    REQUIRE(morph->addTarget(target.get(), normals.get(), MorphGeometry::ABSOLUTE, 0.6f) == 0);
    morph->addLight(headlight.get(), true);
    geode->addDrawable(morph.get());
    osg::ref_ptr<osg::Geometry> plain = scenes::createSphereGeometry(osg::Vec3(0.0f, 0.0f, -1.4f), 0.5f, 24, 12);
    geode->addDrawable(plain.get());
    left->addChild(geode.get());
    root->addChild(left.get());

    // An AnisotropicEffect on a turned sphere: tangents from the texture coordinates (the default), made
    // in the sphere's own space; and one with its procedural field, in object space.
    for (int k = 0; k < 2; ++k)
    {
        osg::ref_ptr<osg::MatrixTransform> turned =
            staticTransform(osg::Matrix::rotate(osg::DegreesToRadians(50.0), 1, 0, 0) *
                            osg::Matrix::translate(k == 0 ? -0.2 : 1.2, 0.0, k == 0 ? 1.1 : -0.6));
        osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
        if (k == 1)
        {
            effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
            effect->setProceduralAxis(osg::Vec3(0, 0, 1));
        }
        osg::ref_ptr<osg::Geode> child = new osg::Geode;
        child->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 0.6f, 32, 16).get());
        effect->addChild(child.get());
        turned->addChild(effect.get());
        root->addChild(turned.get());
    }

    // A still field beside a plain ground of its own, both moved by one transform: the pass would flatten the
    // ground and drop the transform, the field left behind.
    osg::ref_ptr<osg::MatrixTransform> moved = staticTransform(
        osg::Matrix::rotate(osg::DegreesToRadians(20.0), 0, 0, 1) * osg::Matrix::translate(2.6, 0, -1.2));
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setAreaMin(osg::Vec2(-0.8f, -0.8f));
    field->setAreaMax(osg::Vec2(0.8f, 0.8f));
    field->setCount(600);
    field->setWindStrength(0.0f);
    field->setGroundMode(GrassField::GROUND_OFF);
    moved->addChild(field.get());
    osg::ref_ptr<osg::Geode> ground = new osg::Geode;
    ground->addDrawable(osg::createTexturedQuadGeometry(osg::Vec3(-1.0f, -1.0f, -0.01f), osg::Vec3(2.0f, 0.0f, 0.0f),
                                                        osg::Vec3(0.0f, 2.0f, 0.0f)));
    moved->addChild(ground.get());
    root->addChild(moved.get());
    return root;
}

offscreen::RenderSettings view(GLMode mode)
{
    offscreen::RenderSettings s;
    s.width = 160;
    s.height = 96;
    s.glMode = mode;
    s.frameFromBound = false;
    s.view = {osg::Vec3d(0.3, -9.0, 2.0), osg::Vec3d(0.3, 0, 0), osg::Vec3d(0, 0, 1)};
    return s;
}

struct Census : osg::NodeVisitor
{
    Census() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Node& node) override
    {
        if (dynamic_cast<GrassField*>(&node)) ++fields;
        if (dynamic_cast<AnisotropicEffect*>(&node)) ++effects;
        if (node.asTransform()) ++transforms;
        traverse(node);
    }
    void apply(osg::Drawable& drawable) override
    {
        if (MorphGeometry* m = dynamic_cast<MorphGeometry*>(&drawable)) morphs += m->getNumTargets() == 1 ? 1 : 0;
    }
    int morphs = 0, effects = 0, fields = 0, transforms = 0;
};

} // namespace

TEST_CASE("every osgUtil::Optimizer pass leaves every effect drawing what it drew", "[render][optimizer]")
{
    struct Pass
    {
        const char* name;
        unsigned int options;
        bool drawsTheSame = true; ///< false: the pass moves what it does not know (README, Optimizer)
        int transformsLeft = 4;   ///< the morph's transform flattened (3 left), or all four kept
    };
    const Pass passes[] = {
        {"FLATTEN_STATIC_TRANSFORMS", Opt::FLATTEN_STATIC_TRANSFORMS, true, 3},
        // Turns every static transform into a group and rewrites the vertex arrays of the Geodes below it
        // itself, asking no node and calling no functor: the effects stay (copied) but move.
        {"FLATTEN_STATIC_TRANSFORMS_DUPLICATING_SHARED_SUBGRAPHS",
         Opt::FLATTEN_STATIC_TRANSFORMS_DUPLICATING_SHARED_SUBGRAPHS, false, 0},
        {"REMOVE_REDUNDANT_NODES", Opt::REMOVE_REDUNDANT_NODES},
        {"REMOVE_LOADED_PROXY_NODES", Opt::REMOVE_LOADED_PROXY_NODES},
        {"COMBINE_ADJACENT_LODS", Opt::COMBINE_ADJACENT_LODS},
        {"SHARE_DUPLICATE_STATE", Opt::SHARE_DUPLICATE_STATE},
        {"MERGE_GEODES", Opt::MERGE_GEODES},
        {"MERGE_GEOMETRY", Opt::MERGE_GEOMETRY},
        {"MAKE_FAST_GEOMETRY", Opt::MAKE_FAST_GEOMETRY},
        {"CHECK_GEOMETRY", Opt::CHECK_GEOMETRY},
        {"SPATIALIZE_GROUPS", Opt::SPATIALIZE_GROUPS},
        {"COPY_SHARED_NODES", Opt::COPY_SHARED_NODES},
        {"TRISTRIP_GEOMETRY", Opt::TRISTRIP_GEOMETRY},
        {"TESSELLATE_GEOMETRY", Opt::TESSELLATE_GEOMETRY},
        {"OPTIMIZE_TEXTURE_SETTINGS", Opt::OPTIMIZE_TEXTURE_SETTINGS},
        {"FLATTEN_BILLBOARDS", Opt::FLATTEN_BILLBOARDS},
        {"TEXTURE_ATLAS_BUILDER", Opt::TEXTURE_ATLAS_BUILDER},
        {"STATIC_OBJECT_DETECTION", Opt::STATIC_OBJECT_DETECTION},
        {"INDEX_MESH", Opt::INDEX_MESH},
        {"VERTEX_POSTTRANSFORM", Opt::VERTEX_POSTTRANSFORM},
        {"VERTEX_PRETRANSFORM", Opt::VERTEX_PRETRANSFORM},
        {"BUFFER_OBJECT_SETTINGS", Opt::BUFFER_OBJECT_SETTINGS},
        {"DEFAULT_OPTIMIZATIONS (osgconv, osgviewer)", Opt::DEFAULT_OPTIMIZATIONS, true, 3},
        {"ALL_OPTIMIZATIONS, flattening without duplicating",
         (Opt::ALL_OPTIMIZATIONS & ~Opt::FLATTEN_STATIC_TRANSFORMS_DUPLICATING_SHARED_SUBGRAPHS) |
             Opt::FLATTEN_STATIC_TRANSFORMS,
         true, 3},
    };
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<osg::Image> before = test::renderOrFail(optimizerScene().get(), view(mode));
    for (const Pass& pass : passes)
    {
        INFO(pass.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        osg::ref_ptr<osg::Group> scene = optimizerScene();
        Opt optimizer;
        optimizer.optimize(scene.get(), pass.options);
        Census census;
        scene->accept(census);
        CHECK(census.morphs == 1);
        CHECK(census.effects == 2);
        CHECK(census.fields == 1);
        // Flattened where it may be (the morph's, whose targets follow), kept above the other effects.
        CHECK(census.transforms == pass.transformsLeft);
        osg::ref_ptr<osg::Image> after = test::renderOrFail(scene.get(), view(mode));
        if (!pass.drawsTheSame) continue;
        // Measured 0/255 for every pass in both modes (flattened vertices, rounded again, land where they
        // were drawn); a few pixels at a silhouette may flip on another machine's float rounding.
        test::Tolerance t;
        t.maxDelta = 255.0;
        t.meanDelta = 0.05;
        t.pixelThreshold = 24.0;
        t.maxFractionOver = 0.001;
        const test::Comparison c = test::compareImages(*after, *before, t);
        INFO(c.summary());
        CHECK(c.passed);
    }
}
