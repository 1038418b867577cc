/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * libosgShaderFXAnimation (target osgShaderFX::osgShaderFXAnimation, pkg-config osgShaderFXAnimation):
 * osgAnimation's morphs and their channels on osgShaderFX's MorphGeometry.
 */
#ifndef OSGSHADERFX_MORPHGEOMETRYANIMATION_H
#define OSGSHADERFX_MORPHGEOMETRYANIMATION_H 1

#include <osgShaderFX/Export.h>
#include <osgShaderFX/MorphGeometry.h>

#include <osgAnimation/MorphGeometry>

#include <map>
#include <set>
#include <string>

namespace osgShaderFX {

/** osgAnimation's morph callback for osgShaderFX's MorphGeometry as well: linked to an animation's channels
 * as osgAnimation::UpdateMorph is (by its target names; a channel named by a target's index drives that
 * target), it gives each channel's value, every update, to the weight of that target of every MorphGeometry
 * drawn under its node whose WeightMode is ANIMATED. As an extension, a channel named by a target's name
 * (getTargetName()) drives the target of that name. The osgAnimation::MorphGeometry drawables under the node
 * (a RigGeometry's source among them) it leaves to osgAnimation::UpdateMorph, which it is. A value below 0
 * is skipped, as osgAnimation skips it; a value that is not finite sets 0; a channel naming no target of a
 * morph is left out: each of these with one message per callback and channel.
 */
class OSGSHADERFXANIMATION_EXPORT UpdateMorph : public osgAnimation::UpdateMorph
{
public:
    /// A callback linked to the channels whose target name is one of its target names (addTarget()).
    explicit UpdateMorph(const std::string& name = std::string());
    /// Takes `morph`'s name, target names and nested callback, so that it can stand in for it.
    explicit UpdateMorph(const osgAnimation::UpdateMorph& morph);
    /// A copy (target names and nested callback; linked again by the animation manager).
    UpdateMorph(const UpdateMorph& copy, const osg::CopyOp& copyop);

    /// @cond INTERNAL
    META_Object(osgShaderFX, UpdateMorph);
    /// @endcond

    /// Update: the channels' values to the weights of the morphs under `node`, then osgAnimation's own.
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override;
    /// A float channel named by a target's index (osgAnimation's way) or by a target's name.
    bool link(osgAnimation::Channel* channel) override;
    using osgAnimation::UpdateMorph::link;

    /// The channels linked by a target's name.
    unsigned int getNumNamedChannels() const { return static_cast<unsigned int>(_namedTargets.size()); }

protected:
    /// @cond INTERNAL
    ~UpdateMorph() override {}
    void drive(MorphGeometry& morph);
    bool reportOnce(const std::string& key);

    std::map<std::string, osg::ref_ptr<osgAnimation::FloatTarget>> _namedTargets;
    std::set<std::string> _reported; ///< what was said once
    /// @endcond
};

/// What convertAnimationMorphs() did.
struct MorphConversionReport
{
    unsigned int converted = 0;          ///< osgAnimation::MorphGeometry drawables replaced
    unsigned int callbacks = 0;          ///< osgAnimation::UpdateMorph callbacks replaced by osgShaderFX's
    unsigned int managers = 0;           ///< animation managers told to link their channels again
    unsigned int leftInRigs = 0;         ///< morphs left to osgAnimation: a RigGeometry's source (README)
    unsigned int refused = 0;            ///< morphs left to osgAnimation: no Vec3Array vertices, over 32 targets
    unsigned int placeholderTargets = 0; ///< targets that could not be used, kept at zero displacement
};

/** An osgShaderFX MorphGeometry that draws what `source` draws: its geometry (arrays copied, its StateSet,
 * name, callbacks but osgAnimation's UpdateMorphGeometry), its unmorphed shape (the vertex and normal
 * sources where set) as the base, each target with its geometry's name and its weight, ABSOLUTE for the
 * NORMALIZED method and RELATIVE for RELATIVE, MorphNormals as `source` has it, WeightMode STATIC. A target
 * that cannot be used (no Vec3Array vertices, another vertex count, NaN) is kept as a target of zero
 * displacement under its name, with one message, so that channels naming targets by index still drive the
 * right ones. Returns null, with a message, for a source without Vec3Array vertices or with more than
 * MorphGeometry::getMaxNumTargets() targets.
 */
OSGSHADERFXANIMATION_EXPORT osg::ref_ptr<MorphGeometry> convertAnimationMorph(const osgAnimation::MorphGeometry& source,
                                                                              MorphConversionReport* report = nullptr);

/** Replaces every osgAnimation::MorphGeometry under `root` by convertAnimationMorph()'s (in every parent),
 * but a RigGeometry's source, which osgAnimation skins on the CPU from its arrays and so is left to it.
 * Each osgAnimation::UpdateMorph callback of a node that held a converted morph becomes an
 * osgShaderFX::UpdateMorph (the rest of its callback chain kept), and the morphs it drives get WeightMode
 * ANIMATED; every animation manager under `root` links its channels again (one above it needs dirty()).
 */
OSGSHADERFXANIMATION_EXPORT MorphConversionReport convertAnimationMorphs(osg::Node& root);

} // namespace osgShaderFX

#endif
