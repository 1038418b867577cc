/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ExampleControls.h"

#include <osg/ApplicationUsage>
#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osgText/Text>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace osgShaderFX {
namespace examples {

namespace {

/// Every node of type T under a node, each once.
template <class T> struct FindAll : osg::NodeVisitor
{
    FindAll() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Node& node) override
    {
        add(dynamic_cast<T*>(&node));
        traverse(node);
    }
    void apply(osg::Drawable& drawable) override { add(dynamic_cast<T*>(&drawable)); }
    void add(T* t)
    {
        if (t && std::find(found.begin(), found.end(), t) == found.end()) found.push_back(t);
    }
    std::vector<osg::ref_ptr<T>> found;
};

template <class T> std::vector<osg::ref_ptr<T>> findAll(osg::Node& scene)
{
    FindAll<T> find;
    scene.accept(find);
    return find.found;
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0)
{
    char text[160];
    std::snprintf(text, sizeof(text), pattern, a, b, c);
    return text;
}

const char* evaluationName(AnisotropicEffect::Evaluation e)
{
    switch (e)
    {
    case AnisotropicEffect::PER_VERTEX:
        return "PER_VERTEX";
    case AnisotropicEffect::LOOKUP_TEXTURE:
        return "LOOKUP_TEXTURE";
    default:
        return "ANALYTIC";
    }
}

void addAnisotropicControls(Controls& c, const std::vector<osg::ref_ptr<AnisotropicEffect>>& effects)
{
    if (effects.empty()) return;
    c.keys.push_back(
        {'e', "AnisotropicEffect: next Evaluation (PER_VERTEX, LOOKUP_TEXTURE, ANALYTIC)", [effects](double) {
             // In the order of cost: PER_VERTEX, LOOKUP_TEXTURE, ANALYTIC, and round.
             const AnisotropicEffect::Evaluation e0 = effects[0]->getEvaluation();
             const auto next = e0 == AnisotropicEffect::PER_VERTEX       ? AnisotropicEffect::LOOKUP_TEXTURE
                               : e0 == AnisotropicEffect::LOOKUP_TEXTURE ? AnisotropicEffect::ANALYTIC
                                                                         : AnisotropicEffect::PER_VERTEX;
             for (const auto& e : effects) e->setEvaluation(next);
         }});
    c.keys.push_back({'i', "AnisotropicEffect: TableIndexing ANGLE / DOT_PRODUCT", [effects](double) {
                          const auto next = effects[0]->getTableIndexing() == AnisotropicEffect::ANGLE
                                                ? AnisotropicEffect::DOT_PRODUCT
                                                : AnisotropicEffect::ANGLE;
                          for (const auto& e : effects) e->setTableIndexing(next);
                      }});
    c.keys.push_back({'r', "AnisotropicEffect: TableResolution x2 (at most 4096)", [effects](double) {
                          for (const auto& e : effects)
                              e->setTableResolution(std::min(4096, e->getTableResolution() * 2));
                      }});
    c.keys.push_back({'R', "AnisotropicEffect: TableResolution /2 (at least 1)", [effects](double) {
                          for (const auto& e : effects) e->setTableResolution(std::max(1, e->getTableResolution() / 2));
                      }});
    c.keys.push_back({'x', "AnisotropicEffect: Exponent x1.5 (at most 10000)", [effects](double) {
                          for (const auto& e : effects)
                              e->setExponent(std::min(10000.0f, std::max(1.0f, e->getExponent() * 1.5f)));
                      }});
    c.keys.push_back({'X', "AnisotropicEffect: Exponent /1.5", [effects](double) {
                          for (const auto& e : effects) e->setExponent(e->getExponent() / 1.5f);
                      }});
    c.settings.push_back([effects] {
        std::string evaluations;
        for (const auto& e : effects)
            evaluations += std::string(evaluations.empty() ? "" : " / ") + evaluationName(e->getEvaluation());
        const AnisotropicEffect& first = *effects[0];
        return "Aniso: " + evaluations +
               format(", Exponent %.4g, table %.0f ", first.getExponent(), first.getTableResolution()) +
               (first.getTableIndexing() == AnisotropicEffect::ANGLE ? "ANGLE" : "DOT_PRODUCT");
    });
}

void addMorphControls(Controls& c, const std::vector<osg::ref_ptr<MorphGeometry>>& morphs)
{
    if (morphs.empty()) return;
    // What each morph played with, to play it again after a pause.
    struct Played
    {
        MorphGeometry::WeightMode mode;
        std::vector<float> weights;
    };
    auto played = std::make_shared<std::vector<Played>>();
    for (const auto& m : morphs)
    {
        Played p{m->getWeightMode() == MorphGeometry::STATIC ? MorphGeometry::TIME_DRIVEN : m->getWeightMode(), {}};
        for (unsigned int i = 0; i < m->getNumTargets(); ++i)
            p.weights.push_back(m->getWeightMode() == MorphGeometry::STATIC ? 1.0f : m->getWeight(i));
        played->push_back(p);
    }
    auto pause = [morphs](double t) {
        for (const auto& m : morphs)
            if (m->getWeightMode() != MorphGeometry::STATIC)
            {
                const std::vector<float> now = m->effectiveWeights(t);
                m->setWeightMode(MorphGeometry::STATIC);
                for (unsigned int i = 0; i < now.size(); ++i) m->setWeight(i, now[i]);
            }
    };
    c.keys.push_back({'p', "MorphGeometry: play / pause (paused, the shape of that moment stays)",
                      [morphs, played, pause](double t) {
                          if (morphs[0]->getWeightMode() != MorphGeometry::STATIC)
                          {
                              pause(t);
                              return;
                          }
                          for (std::size_t k = 0; k < morphs.size(); ++k)
                          {
                              for (unsigned int i = 0; i < (*played)[k].weights.size(); ++i)
                                  morphs[k]->setWeight(i, (*played)[k].weights[i]);
                              morphs[k]->setWeightMode((*played)[k].mode);
                          }
                      }});
    auto nudge = [morphs, pause](double t, float by) {
        pause(t);
        for (const auto& m : morphs)
            if (m->getNumTargets() > 0) m->setWeight(0, std::min(1.0f, std::max(0.0f, m->getWeight(0) + by)));
    };
    c.keys.push_back(
        {']', "MorphGeometry: pause, weight of the first target +0.1", [nudge](double t) { nudge(t, 0.1f); }});
    c.keys.push_back(
        {'[', "MorphGeometry: pause, weight of the first target -0.1", [nudge](double t) { nudge(t, -0.1f); }});
    c.settings.push_back([morphs] {
        const MorphGeometry& m = *morphs[0];
        if (m.getWeightMode() == MorphGeometry::STATIC)
            return format("Morph: paused, weight %.2f", m.getNumTargets() ? m.getWeight(0) : 0.0);
        return format("Morph: playing, Period %.3g s", m.getPeriod());
    });
}

void addGrassControls(Controls& c, const std::vector<osg::ref_ptr<GrassField>>& fields)
{
    if (fields.empty()) return;
    auto turn = [fields](float degrees) {
        const float a = osg::DegreesToRadians(degrees);
        for (const auto& f : fields)
        {
            const osg::Vec2 d = f->getWindDirection();
            f->setWindDirection(
                osg::Vec2(d.x() * std::cos(a) - d.y() * std::sin(a), d.x() * std::sin(a) + d.y() * std::cos(a)));
        }
    };
    c.keys.push_back({'w', "GrassField: WindStrength +0.25", [fields](double) {
                          for (const auto& f : fields) f->setWindStrength(f->getWindStrength() + 0.25f);
                      }});
    c.keys.push_back({'W', "GrassField: WindStrength -0.25 (at least 0)", [fields](double) {
                          for (const auto& f : fields) f->setWindStrength(std::max(0.0f, f->getWindStrength() - 0.25f));
                      }});
    c.keys.push_back({'d', "GrassField: WindDirection +30 degrees", [turn](double) { turn(30.0f); }});
    c.keys.push_back({'D', "GrassField: WindDirection -30 degrees", [turn](double) { turn(-30.0f); }});
    c.keys.push_back({'c', "GrassField: Count x2", [fields](double) {
                          for (const auto& f : fields)
                              f->setCount(std::min(GrassField::getMaxCount(), std::max(1u, f->getCount() * 2)));
                      }});
    c.keys.push_back({'C', "GrassField: Count /2", [fields](double) {
                          for (const auto& f : fields) f->setCount(f->getCount() / 2);
                      }});
    c.settings.push_back([fields] {
        const GrassField& f = *fields[0];
        const osg::Vec2 d = f.getWindDirection();
        return format("Grass: Count %.0f, wind %.2f at %.0f deg", f.getCount(), f.getWindStrength(),
                      osg::RadiansToDegrees(std::atan2(d.y(), d.x())));
    });
}

class KeyHandler : public osgGA::GUIEventHandler
{
public:
    explicit KeyHandler(const Controls& controls) : _controls(controls) {}

    bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter&, osg::Object*, osg::NodeVisitor* nv) override
    {
        if (ea.getEventType() != osgGA::GUIEventAdapter::KEYDOWN) return false;
        const double t = nv && nv->getFrameStamp() ? nv->getFrameStamp()->getSimulationTime() : ea.getTime();
        for (const KeyBinding& k : _controls.keys)
            if (k.key == ea.getKey())
            {
                k.action(t);
                return true;
            }
        return false;
    }

    void getUsage(osg::ApplicationUsage& usage) const override
    {
        for (const KeyBinding& k : _controls.keys)
            usage.addKeyboardMouseBinding(std::string(1, char(k.key)), k.description);
    }

private:
    Controls _controls;
};

/// Keeps the overlay's text current: the settings as soon as a key changes them, the mean frame time of the
/// last frames twice a second. The text is laid out again only when it changed.
class OverlayUpdate : public osg::Drawable::UpdateCallback
{
public:
    explicit OverlayUpdate(const Controls& controls) : _controls(controls) {}

    void update(osg::NodeVisitor* nv, osg::Drawable* drawable) override
    {
        const double now = nv->getFrameStamp() ? nv->getFrameStamp()->getReferenceTime() : 0.0;
        if (_last >= 0.0)
        {
            const double ms = (now - _last) * 1000.0;
            _meanMs = _meanMs < 0.0 ? ms : 0.9 * _meanMs + 0.1 * ms;
        }
        _last = now;
        if (_meanMs >= 0.0 && now - _shownAt >= 0.5)
        {
            _frame = format("frame %.1f ms", _meanMs) + "\n";
            _shownAt = now;
        }
        const std::string text = _controls.text() + _frame + "h: keys";
        if (text == _shown) return;
        _shown = text;
        static_cast<osgText::Text*>(drawable)->setText(text);
    }

private:
    Controls _controls;
    double _last = -1.0;
    double _meanMs = -1.0;
    double _shownAt = -1e30;
    std::string _frame; ///< the frame-time line as last shown
    std::string _shown; ///< the whole text as last set
};

} // namespace

std::string Controls::text() const
{
    std::string text;
    for (const auto& line : settings) text += line() + "\n";
    return text;
}

Controls controlsFor(osg::Node& scene)
{
    Controls c;
    // The keys change the strand model's evaluation and tables: the effects with another Model have neither.
    std::vector<osg::ref_ptr<AnisotropicEffect>> strands = findAll<AnisotropicEffect>(scene);
    strands.erase(std::remove_if(strands.begin(), strands.end(),
                                 [](const osg::ref_ptr<AnisotropicEffect>& e) {
                                     return e->getModel() != AnisotropicEffect::STRAND;
                                 }),
                  strands.end());
    addAnisotropicControls(c, strands);
    addMorphControls(c, findAll<MorphGeometry>(scene));
    addGrassControls(c, findAll<GrassField>(scene));
    return c;
}

osg::ref_ptr<osgGA::GUIEventHandler> createKeyHandler(const Controls& controls)
{
    return new KeyHandler(controls);
}

osg::ref_ptr<osg::Camera> createOverlay(const Controls& controls, int width, int height)
{
    osg::ref_ptr<osgText::Text> text = new osgText::Text;
    text->setCharacterSize(12.0f);
    text->setPosition(osg::Vec3(8.0f, float(height) - 16.0f, 0.0f));
    text->setColor(osg::Vec4(1.0f, 1.0f, 0.85f, 1.0f));
    text->setBackdropType(osgText::Text::OUTLINE);
    text->setDataVariance(osg::Object::DYNAMIC); // rewritten when its text changes, read by the draw thread
    text->setText(controls.text());
    text->setUpdateCallback(new OverlayUpdate(controls));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(text.get());
    geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    osg::ref_ptr<osg::Camera> hud = new osg::Camera;
    hud->setProjectionMatrixAsOrtho2D(0, width, 0, height);
    hud->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    hud->setViewMatrix(osg::Matrix::identity());
    hud->setClearMask(GL_DEPTH_BUFFER_BIT);
    hud->setRenderOrder(osg::Camera::POST_RENDER);
    hud->setAllowEventFocus(false);
    hud->addChild(geode.get());
    return hud;
}

} // namespace examples
} // namespace osgShaderFX
