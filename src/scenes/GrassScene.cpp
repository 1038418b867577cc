/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassScene.h"

#include <osg/Geode>
#include <osg/NodeCallback>
#include <osg/ShapeDrawable>
#include <osg/ValueObject>
#include <osg/observer_ptr>

#include <cmath>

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

namespace {

// Keeps the ball's transform and the field's obstacle 0 where rollingBallCentre says, at each update.
class RollBall : public osg::NodeCallback
{
public:
    RollBall(GrassField& field, float radius) : _field(&field), _radius(radius) {}
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        osg::ref_ptr<GrassField> field;
        if (_field.lock(field) && nv->getFrameStamp())
        {
            const osg::Vec3 centre = rollingBallCentre(*field, _radius, nv->getFrameStamp()->getSimulationTime());
            static_cast<osg::MatrixTransform*>(node)->setMatrix(osg::Matrix::translate(centre));
            GrassField::Obstacle ball;
            ball.start = ball.end = centre;
            ball.radius = _radius;
            field->setObstacle(0, ball);
        }
        traverse(node, nv);
    }

private:
    osg::observer_ptr<GrassField> _field;
    float _radius;
};

} // namespace

osg::Vec3 rollingBallCentre(const GrassField& field, float radius, double t)
{
    const osg::Vec2 middle = (field.getAreaMin() + field.getAreaMax()) * 0.5f;
    const double angle = 2.0 * osg::PI * t / 12.0;
    return osg::Vec3(middle.x() + float(6.0 * std::cos(angle)), middle.y() + float(6.0 * std::sin(angle)),
                     field.getGroundHeight() + radius);
}

osg::ref_ptr<osg::MatrixTransform> createRollingBall(GrassField& field, float radius)
{
    GrassField::Obstacle ball;
    ball.start = ball.end = rollingBallCentre(field, radius, 0.0);
    ball.radius = radius;
    field.setObstacles({ball});
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), radius)));
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(osg::Matrix::translate(ball.start));
    transform->setName("rolling ball");
    transform->setDataVariance(osg::Object::DYNAMIC);
    transform->addChild(geode.get());
    transform->setUpdateCallback(new RollBall(field, radius));
    return transform;
}

namespace {

// Carries the world back along -x at `speed` m/s of simulation time.
class Fly : public osg::NodeCallback
{
public:
    explicit Fly(double speed) : _speed(speed) {}
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        if (nv->getFrameStamp())
            static_cast<osg::MatrixTransform*>(node)->setMatrix(
                osg::Matrix::translate(-_speed * nv->getFrameStamp()->getSimulationTime(), 0.0, 0.0));
        traverse(node, nv);
    }

private:
    double _speed;
};

} // namespace

osg::ref_ptr<osg::MatrixTransform> carryBack(osg::Node* node, double speed)
{
    osg::ref_ptr<osg::MatrixTransform> world = new osg::MatrixTransform;
    world->addChild(node);
    if (speed != 0.0)
    {
        world->setDataVariance(osg::Object::DYNAMIC);
        world->setUpdateCallback(new Fly(speed));
    }
    return world;
}

osg::ref_ptr<osg::Node> createGrassTerrain(double side, bool fly, double speed)
{
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setName("GrassTerrain");
    const float half = float(0.5 * side);
    field->setAreaMin(osg::Vec2(-half, -half));
    field->setAreaMax(osg::Vec2(half, half));
    field->setDensity(50.0f);
    field->setSeed(1);
    field->setPaging(GrassField::PAGING_ON);
    field->setPageRange(60.0f);
    field->setFadeRange(osg::Vec2(40.0f, 60.0f));
    osg::ref_ptr<osg::MatrixTransform> root = carryBack(field.get(), fly ? speed : 0.0);
    root->setName("GrassTerrain world");
    root->setUserValue("osgShaderFX_homeEye", osg::Vec3d(0.0, 0.0, 1.5));
    root->setUserValue("osgShaderFX_homeCenter", osg::Vec3d(20.0, 0.0, 0.5));
    root->setUserValue("osgShaderFX_nearFarRatio", 1e-5);
    return root;
}

} // namespace scenes
} // namespace osgShaderFX
