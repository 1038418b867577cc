/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassScene.h"

#include <osg/Geode>
#include <osg/NodeCallback>
#include <osg/ShapeDrawable>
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

} // namespace scenes
} // namespace osgShaderFX
