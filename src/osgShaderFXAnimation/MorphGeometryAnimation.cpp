/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/MorphGeometryAnimation.h>

#include <osg/Geode>
#include <osg/Notify>
#include <osgAnimation/AnimationManagerBase>
#include <osgAnimation/Channel>
#include <osgAnimation/RigGeometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace osgShaderFX {

namespace {

// A channel's name as osgAnimation::UpdateMorph reads it: a target's index.
bool isIndex(const std::string& name)
{
    if (name.empty()) return false;
    char* end = nullptr;
    std::strtol(name.c_str(), &end, 10);
    return end == name.c_str() + name.size();
}

osgAnimation::UpdateMorph* animationMorphIn(osg::Callback* callback)
{
    for (; callback; callback = callback->getNestedCallback())
        if (auto* morph = dynamic_cast<osgAnimation::UpdateMorph*>(callback))
            if (!dynamic_cast<UpdateMorph*>(morph)) return morph;
    return nullptr;
}

bool drivenHere(osg::Node& node)
{
    for (osg::Callback* c = node.getUpdateCallback(); c; c = c->getNestedCallback())
        if (dynamic_cast<osgAnimation::UpdateMorph*>(c)) return true;
    return false;
}

// What is under the root: the morphs (each once), the rigs' sources, the animation managers.
struct Collect : osg::NodeVisitor
{
    Collect() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}

    void apply(osg::Node& node) override
    {
        for (osg::Callback* c = node.getUpdateCallback(); c; c = c->getNestedCallback())
            if (auto* manager = dynamic_cast<osgAnimation::AnimationManagerBase*>(c)) managers.push_back(manager);
        traverse(node);
    }

    void apply(osg::Drawable& drawable) override
    {
        if (auto* rig = dynamic_cast<osgAnimation::RigGeometry*>(&drawable))
        {
            if (auto* source = dynamic_cast<osgAnimation::MorphGeometry*>(rig->getSourceGeometry()))
                if (std::find(rigSources.begin(), rigSources.end(), source) == rigSources.end())
                    rigSources.push_back(source);
        }
        else if (auto* morph = dynamic_cast<osgAnimation::MorphGeometry*>(&drawable))
        {
            if (std::find(morphs.begin(), morphs.end(), morph) == morphs.end()) morphs.push_back(morph);
        }
        apply(static_cast<osg::Node&>(drawable));
    }

    std::vector<osg::ref_ptr<osgAnimation::MorphGeometry>> morphs, rigSources;
    std::vector<osg::ref_ptr<osgAnimation::AnimationManagerBase>> managers;
};

} // namespace

UpdateMorph::UpdateMorph(const std::string& name) : osgAnimation::UpdateMorph(name) {}

UpdateMorph::UpdateMorph(const osgAnimation::UpdateMorph& morph)
    : osg::Object(morph, osg::CopyOp::SHALLOW_COPY), osg::Callback(morph, osg::CopyOp::SHALLOW_COPY),
      osgAnimation::UpdateMorph(morph, osg::CopyOp::SHALLOW_COPY)
{}

UpdateMorph::UpdateMorph(const UpdateMorph& copy, const osg::CopyOp& copyop)
    : osg::Object(copy, copyop), osg::Callback(copy, copyop), osgAnimation::UpdateMorph(copy, copyop)
{}

bool UpdateMorph::reportOnce(const std::string& key)
{
    return _reported.insert(key).second;
}

bool UpdateMorph::link(osgAnimation::Channel* channel)
{
    if (!channel) return false;
    const std::string& name = channel->getName();
    // osgAnimation's: the channel's name a target's index.
    if (isIndex(name)) return osgAnimation::UpdateMorph::link(channel);
    if (name.empty()) return false;
    osg::ref_ptr<osgAnimation::FloatTarget>& target = _namedTargets[name];
    if (!target) target = new osgAnimation::FloatTarget;
    if (channel->setTarget(target.get())) return true;
    OSG_WARN << "osgShaderFX::UpdateMorph '" << getName() << "': channel '" << name
             << "' is not a float channel; it drives no weight" << std::endl;
    _namedTargets.erase(name);
    return false;
}

void UpdateMorph::drive(MorphGeometry& morph)
{
    // Every update: no string is made unless something is said (once).
    auto who = [this]() { return "osgShaderFX::UpdateMorph '" + getName() + "'"; };
    if (morph.getWeightMode() != MorphGeometry::ANIMATED)
    {
        if ((!_weightTargets.empty() || !_namedTargets.empty()) && reportOnce("mode:" + morph.getName()))
            OSG_WARN << who() << ": MorphGeometry '" << morph.getName()
                     << "' does not take its weights from the animation (its WeightMode is not ANIMATED)" << std::endl;
        return;
    }
    // `channel` names the channel for a message: its index or its name.
    auto give = [&](unsigned int index, const auto& channel, float value) {
        if (!std::isfinite(value))
        {
            if (reportOnce("nan:" + channel()))
                OSG_WARN << who() << ": channel '" << channel() << "' gives " << value
                         << " (NaN keys?); weight 0 instead" << std::endl;
            value = 0.0f;
        }
        // osgAnimation::UpdateMorph skips negative values.
        if (value < 0.0f) return;
        if (morph.getWeight(index) != value) morph.setWeight(index, value);
    };
    for (const auto& linked : _weightTargets)
    {
        auto channel = [&]() { return std::to_string(linked.first); };
        if (linked.first < 0 || unsigned(linked.first) >= morph.getNumTargets())
        {
            if (reportOnce("index:" + channel() + ":" + morph.getName()))
                OSG_WARN << who() << ": channel '" << channel() << "' names no target of MorphGeometry '"
                         << morph.getName() << "' (" << morph.getNumTargets() << " targets); it drives nothing"
                         << std::endl;
            continue;
        }
        give(unsigned(linked.first), channel, linked.second->getValue());
    }
    for (const auto& linked : _namedTargets)
    {
        auto channel = [&]() { return linked.first; };
        unsigned int index = 0;
        while (index < morph.getNumTargets() && morph.getTargetName(index) != linked.first) ++index;
        if (index == morph.getNumTargets())
        {
            if (reportOnce("name:" + linked.first + ":" + morph.getName()))
                OSG_WARN << who() << ": channel '" << linked.first << "' names no target of MorphGeometry '"
                         << morph.getName() << "'; it drives nothing" << std::endl;
            continue;
        }
        give(index, channel, linked.second->getValue());
    }
}

void UpdateMorph::operator()(osg::Node* node, osg::NodeVisitor* nv)
{
    if (node && nv && nv->getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR)
        if (osg::Group* group = node->asGroup())
            for (unsigned int i = 0; i < group->getNumChildren(); ++i)
                if (auto* morph = dynamic_cast<MorphGeometry*>(group->getChild(i))) drive(*morph);
    // osgAnimation's morphs under the node, and the traversal.
    osgAnimation::UpdateMorph::operator()(node, nv);
}

osg::ref_ptr<MorphGeometry> convertAnimationMorph(const osgAnimation::MorphGeometry& source,
                                                  MorphConversionReport* report)
{
    MorphConversionReport ignored;
    MorphConversionReport& r = report ? *report : ignored;
    const std::string who = "osgShaderFX::convertAnimationMorph '" + source.getName() + "'";
    const auto* drawn = dynamic_cast<const osg::Vec3Array*>(source.getVertexArray());
    // The unmorphed shape: osgAnimation keeps it apart once its software morph has run.
    const osg::Vec3Array* base = source.getVertexSource();
    if (!base || !drawn || base->size() != drawn->size()) base = drawn;
    if (!base || base->empty())
    {
        OSG_WARN << who << " left to osgAnimation: it has no Vec3Array vertices" << std::endl;
        ++r.refused;
        return nullptr;
    }
    const osgAnimation::MorphGeometry::MorphTargetList& targets = source.getMorphTargetList();
    if (targets.size() > MorphGeometry::getMaxNumTargets())
    {
        OSG_WARN << who << " left to osgAnimation: " << targets.size() << " targets, osgShaderFX::MorphGeometry takes "
                 << MorphGeometry::getMaxNumTargets() << std::endl;
        ++r.refused;
        return nullptr;
    }

    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(source, osg::CopyOp::DEEP_COPY_ARRAYS);
    morph->setVertexArray(new osg::Vec3Array(base->begin(), base->end()));
    const auto* drawnNormals = dynamic_cast<const osg::Vec3Array*>(source.getNormalArray());
    const osg::Vec3Array* baseNormals = source.getNormalSource();
    if (baseNormals && drawnNormals && baseNormals->size() == drawnNormals->size())
    {
        osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(baseNormals->begin(), baseNormals->end());
        normals->setBinding(drawnNormals->getBinding());
        morph->setNormalArray(normals.get());
    }
    // osgAnimation's software morph would write into the new geometry's arrays.
    osg::Callback* update = morph->getUpdateCallback();
    if (dynamic_cast<osgAnimation::UpdateMorphGeometry*>(update)) morph->setUpdateCallback(update->getNestedCallback());
    morph->setMorphNormals(source.getMorphNormals());
    morph->setWeightMode(MorphGeometry::STATIC);

    const MorphGeometry::TargetType type =
        source.getMethod() == osgAnimation::MorphGeometry::RELATIVE ? MorphGeometry::RELATIVE : MorphGeometry::ABSOLUTE;
    const osg::ref_ptr<osg::Vec3Array> none = new osg::Vec3Array(base->size());
    for (unsigned int i = 0; i < targets.size(); ++i)
    {
        const osg::Geometry* geometry = targets[i].getGeometry();
        const std::string name = geometry ? geometry->getName() : std::string();
        const auto* positions = geometry ? dynamic_cast<const osg::Vec3Array*>(geometry->getVertexArray()) : nullptr;
        const auto* normals = geometry ? dynamic_cast<const osg::Vec3Array*>(geometry->getNormalArray()) : nullptr;
        int added = -1;
        // One message for a target that cannot be used: here, or addTarget's.
        if (!positions)
        {
            OSG_WARN << who << ": target " << i << " '" << name << "' has no Vec3Array vertices; it moves nothing"
                     << std::endl;
        }
        else if (positions->size() != base->size())
        {
            OSG_WARN << who << ": target " << i << " '" << name << "' has " << positions->size() << " vertices for "
                     << base->size() << "; it moves nothing" << std::endl;
        }
        else
        {
            added = morph->addTarget(positions, normals, type, targets[i].getWeight(), name);
        }
        if (added >= 0) continue;
        // Kept in its place, moving nothing: channel i still drives target i.
        morph->addTarget(none.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, name);
        ++r.placeholderTargets;
    }
    ++r.converted;
    return morph;
}

MorphConversionReport convertAnimationMorphs(osg::Node& root)
{
    MorphConversionReport report;
    Collect collect;
    root.accept(collect);
    std::vector<osg::ref_ptr<osg::Node>> driving;
    for (const auto& source : collect.rigSources)
    {
        OSG_NOTICE << "osgShaderFX::convertAnimationMorphs: '" << source->getName()
                   << "' is a RigGeometry's source and is left to osgAnimation (its skinning reads the morphed "
                      "arrays on the CPU)"
                   << std::endl;
        ++report.leftInRigs;
    }
    for (const auto& source : collect.morphs)
    {
        // Drawn in the graph and a rig's source as well: the rig would skin the old one.
        if (std::find(collect.rigSources.begin(), collect.rigSources.end(), source) != collect.rigSources.end())
            continue;
        osg::ref_ptr<MorphGeometry> morph = convertAnimationMorph(*source, &report);
        if (!morph) continue;
        const osg::Node::ParentList parents = source->getParents();
        for (osg::Group* parent : parents)
        {
            if (drivenHere(*parent))
            {
                morph->setWeightMode(MorphGeometry::ANIMATED);
                if (std::find(driving.begin(), driving.end(), parent) == driving.end()) driving.push_back(parent);
            }
            parent->replaceChild(source.get(), morph.get());
        }
    }
    for (const auto& node : driving)
    {
        // Every osgAnimation::UpdateMorph in the chain, in its place.
        osg::Callback* previous = nullptr;
        for (osg::Callback* c = node->getUpdateCallback(); c;)
        {
            osgAnimation::UpdateMorph* theirs = animationMorphIn(c);
            if (theirs != c)
            {
                previous = c;
                c = c->getNestedCallback();
                continue;
            }
            osg::ref_ptr<UpdateMorph> ours = new UpdateMorph(*theirs);
            if (previous)
                previous->setNestedCallback(ours.get());
            else
                node->setUpdateCallback(ours.get());
            ++report.callbacks;
            previous = ours.get();
            c = ours->getNestedCallback();
        }
    }
    if (report.callbacks > 0)
        for (const auto& manager : collect.managers)
        {
            manager->dirty();
            ++report.managers;
        }
    return report;
}

} // namespace osgShaderFX
