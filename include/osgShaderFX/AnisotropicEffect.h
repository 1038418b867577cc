/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_ANISOTROPICEFFECT_H
#define OSGSHADERFX_ANISOTROPICEFFECT_H 1

#include <osgShaderFX/AnisotropicEffectProperties.h>
#include <osgShaderFX/EffectLights.h>
#include <osgShaderFX/Export.h>

#include <osg/Group>
#include <osg/Image>
#include <osg/Light>
#include <osg/Program>
#include <osg/Texture2D>
#include <osg/Uniform>
#include <osg/Vec3>
#include <osg/Vec4>

#include <OpenThreads/Mutex>

#include <array>
#include <atomic>
#include <memory>
#include <vector>

namespace osgShaderFX {

namespace detail {
struct TextureUnitUse;
class FogStates;
class ShadowStates;
class FlattenGuard;
using GLObjectList = std::vector<osg::ref_ptr<osg::Object>>;
} // namespace detail

/** Draws its children with strand-based anisotropic lighting (Banks; Heidrich & Seidel): brushed metal,
 * satin, hair. From the strand tangent T, the light L and the view V:
 *
 *     L.N' = sqrt(1 - (L.T)^2)
 *     V.R' = sqrt(1 - (L.T)^2) sqrt(1 - (V.T)^2) - (L.T)(V.T)
 *     I    = ambient + sum over lights ( diffuse Id L.N' + specular Is max(V.R', 0)^exponent )
 *
 * evaluated per fragment exactly (ANALYTIC, the default), per fragment from a table (LOOKUP_TEXTURE) or
 * per vertex from a Blinn-Phong table (PER_VERTEX). setModel() picks a different model for the same tangents,
 * evaluated per fragment: HAIR (Kajiya-Kay with Scheuermann's shifted lobes), GGX (glTF's
 * KHR_materials_anisotropy) or WARD. The children keep their unit-0 texture (it multiplies
 * the diffuse colour) and, with CHILD_MATERIAL, their materials; a child's own program wins; a
 * MorphGeometry below morphs and is lit by the effect. Each option is a shader define, and a static effect
 * does no per-frame work. setEnabled(false) draws the children as they are, as osgFX::Effect does.
 * README.md ("AnisotropicEffect") compares it with osgFX::AnisotropicLighting.
 */
class OSGSHADERFX_EXPORT AnisotropicEffect : public osg::Group, public EffectLights
{
public:
    /// How the strand model is evaluated.
    enum Evaluation
    {
        ANALYTIC = 0,       ///< the formula per fragment (reference, default)
        LOOKUP_TEXTURE = 1, ///< per fragment: L and V in tangent space, one table fetch per light
        PER_VERTEX = 2      ///< per vertex: L.N and N.H to a Blinn-Phong table, one fetch per light
    };

    /// How the LOOKUP_TEXTURE table is addressed.
    enum TableIndexing
    {
        DOT_PRODUCT = 0, ///< u = (L.T + 1) / 2, v = (V.T + 1) / 2 (the thesis)
        ANGLE = 1        ///< u = acos(L.T) / pi, v = acos(V.T) / pi: error spread evenly (default)
    };

    /// Where k_a, k_d and k_s come from.
    enum MaterialSource
    {
        EFFECT_MATERIAL = 0, ///< the effect's AmbientColor, DiffuseColor and SpecularColor (default)
        CHILD_MATERIAL = 1   ///< the osg::Material the children are drawn with (gl_FrontMaterial)
    };

    /// Filtering of the table, generated or the user's.
    enum TableFilter
    {
        LINEAR = 0, ///< bilinear (default)
        NEAREST = 1
    };

    /// The lighting model (README, *Lighting models*); only the chosen one is in the program.
    enum Model
    {
        STRAND = 0, ///< Banks / Heidrich-Seidel strands, above (default); the only one with tables
        HAIR = 1,   ///< Kajiya-Kay diffuse and Scheuermann's two shifted, tinted specular lobes
        GGX = 2,    ///< anisotropic GGX with Smith visibility, parameterised as glTF's KHR_materials_anisotropy
        WARD = 3    ///< Ward's anisotropic Gaussian lobe with a Lambertian diffuse
    };

    /// Where the strand tangent comes from.
    enum TangentSource
    {
        AUTOMATIC = 0,         ///< ATTRIBUTE when the geometry has one, else generated from texcoords, else PROCEDURAL
        TANGENT_ATTRIBUTE = 1, ///< vertex attribute getTangentAttributeIndex() (xyz, object space)
        TANGENT_MAP = 2,       ///< getTangentMap(): RGB = (xyz + 1) / 2, object space, at texture coordinate 0
        PROCEDURAL = 3         ///< tangents circling getProceduralAxis() through getProceduralCenter()
    };

    AnisotropicEffect();
    /// A copy; derived state (program, table) is rebuilt for it on its first cull.
    AnisotropicEffect(const AnisotropicEffect& copy, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
    META_Node(osgShaderFX, AnisotropicEffect);

    // setX() and getX() for every row of AnisotropicEffectProperties.h whose kind is ENUM, BOOL, INT, FLOAT,
    // VEC3 or VEC4 (the row says its type, default, range, unit and what it does): Evaluation, Exponent,
    // the colours, Enabled (false draws the children as they are), UseChildTexture (one texture fetch per
    // fragment: switch it off where no child has a texture), MaterialSource (CHILD_MATERIAL reads
    // gl_FrontMaterial; Exponent stays the effect's), Opacity and the rest.
    OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(OSGSHADERFX_PROPERTY_ACCESSORS)

    /// The most texels per side of a generated table.
    static int getMaxTableResolution() { return 4096; }

    /// A user table replacing the generated one (osgFX compatibility): RGB
    /// diffuse term, A specular term, addressed as getTableIndexing() says
    /// (PER_VERTEX: u = L.N, v = N.H). Null (default) generates the table.
    void setLookupImage(osg::Image* image);
    /// The user's table, or null.
    osg::Image* getLookupImage() const { return _lookupImage.get(); }

    /// Generic vertex attribute holding tangents; default 6 (free in both OSG modes).
    void setTangentAttributeIndex(int index);
    /// The generic vertex attribute read as the tangent.
    int getTangentAttributeIndex() const { return _properties.TangentAttributeIndex; }

    /// The tangent map for TANGENT_MAP.
    void setTangentMap(osg::Image* image);
    /// The tangent map, or null.
    osg::Image* getTangentMap() const { return _tangentMap.get(); }

    /// Axis of PROCEDURAL tangents, object space, not zero; default +z.
    void setProceduralAxis(const osg::Vec3& axis);
    /// The axis procedural tangents circle.
    const osg::Vec3& getProceduralAxis() const { return _properties.ProceduralAxis; }

    /// Optional texture multiplying the diffuse colour (texture coordinate 0); default none.
    void setDiffuseMap(osg::Image* image);
    /// The diffuse map, or null.
    osg::Image* getDiffuseMap() const { return _diffuseMap.get(); }
    /// Optional specular map: its alpha (the thesis's layout) multiplies the specular colour; default none.
    void setSpecularMap(osg::Image* image);
    /// The specular map, or null.
    osg::Image* getSpecularMap() const { return _specularMap.get(); }

    /// HAIR's shift map (texture coordinate 0): R - 0.5 is added to both lobes' shifts, G is the noise that
    /// masks the secondary lobe (HairNoise says how much); default none. An image without pixels is refused
    /// with a message.
    void setHairShiftMap(osg::Image* image);
    /// The hair shift map, or null.
    osg::Image* getHairShiftMap() const { return _hairShiftMap.get(); }
    /// GGX's direction texture as glTF's anisotropyTexture (texture coordinate 0): RG the direction in
    /// tangent, bitangent space as (x + 1) / 2, B multiplying AnisotropyStrength; default none. An image
    /// without pixels is refused with a message.
    void setAnisotropyTexture(osg::Image* image);
    /// The anisotropy texture, or null.
    osg::Image* getAnisotropyTexture() const { return _anisotropyTexture.get(); }

    // The lights (EffectLights): summed, 1..8; in compatibility mode gl_LightSource[n] for each given
    // light's number n (osgviewer's headlight is light 0), in aliasing mode the given lights' values.

    /// Finds the tangents of every child geometry under the effect's TangentSource: with AUTOMATIC (or
    /// TANGENT_ATTRIBUTE), a tangent array at TangentAttributeIndex that is usable is kept (a
    /// wrong-sized one dropped, non-finite entries zeroed), and with AUTOMATIC one is generated from
    /// texture coordinate 0 where a geometry has none, and added to that geometry (the user's geometry
    /// then holds it, as osgUtil::TangentSpaceGenerator's users expect). Runs by itself once the effect
    /// is complete: when a file's effect has been read whole, and at the first cull after a child or a
    /// tangent property changed (never while a file is still being read); call it after changing a
    /// child's arrays or its StateSets' unit-0 TexGen or TexEnv (which it marks for the child texture:
    /// README, *Unit 0 below an effect*), or before intersecting. Returns the geometries seen.
    unsigned int prepareTangents();

    /// The table the effect samples (generated or the user's), built lazily;
    /// null in ANALYTIC mode and with a Model other than STRAND.
    osg::Image* getTable();

    /// The StateSet the effect pushes for its children (program, uniforms,
    /// textures, SFX_ANISO_* defines), rebuilt first if a setter changed
    /// something. For inspection: changes to it are lost at the next rebuild.
    const osg::StateSet* getEffectStateSet();

    /// Generates a table: RGB = L.N' (diffuse term), A = max(V.R', 0)^n for
    /// LOOKUP_TEXTURE, or RGB = max(L.N, 0), A = max(N.H, 0)^n for PER_VERTEX,
    /// sampled at texel centres; GL_RGBA/GL_FLOAT.
    static osg::ref_ptr<osg::Image> createTable(Evaluation evaluation, TableIndexing indexing, int resolution,
                                                float exponent);

    /// The strand model itself (what ANALYTIC evaluates), for unit vectors' dot products.
    static void strandTerms(double lt, double vt, double& diffuse, double& specularBase);

    // osg::Node
    /// Cull: pushes the effect's state for the children (rebuilt first if a setter changed it, the
    /// tangents prepared first if the children changed).
    /// A traversal that reaches the effect again from below it (a cycle) stops there, with one message.
    void traverse(osg::NodeVisitor& nv) override;
    /// osg::Group's, except that a cycle gives an empty bound there (with one message), not a stack overflow.
    osg::BoundingSphere computeBound() const override;
    /// osg::Group's; the children's tangents are prepared at the next cull (see prepareTangents()). Here and
    /// in insertChild(), replaceChild() and setChild() a child that is the effect or holds it is refused with a
    /// message: it would make a cycle.
    bool addChild(osg::Node* child) override;
    /// osg::Group's; the children's tangents are prepared at the next cull.
    bool insertChild(unsigned int index, osg::Node* child) override;
    /// osg::Group's; the children's tangents are prepared at the next cull.
    bool replaceChild(osg::Node* origChild, osg::Node* newChild) override;
    /// osg::Group's; the children's tangents are prepared at the next cull.
    bool setChild(unsigned int i, osg::Node* node) override;
    /// Forwarded to the children and the effect's own state.
    void resizeGLObjectBuffers(unsigned int maxSize) override;
    /// Forwarded to the children and the effect's own state.
    void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
    /// @cond INTERNAL
    ~AnisotropicEffect() override;

    void dirtyState() { _stateDirty = true; }
    void dirtyTable() { _tableDirty = true; }
    void rebuild();
    void traverseChildren(osg::NodeVisitor& nv);
    void rebuildTable();
    unsigned int prepareTangentsLocked();
    bool closesCycle(const osg::Node* child, const char* call) const;
    std::array<int, 5> assignUnits() const;
    void addModelState(osg::StateSet& ss) const;
    osg::Image* modelMap() const;
    void propertyChanged(unsigned int rebuilds);
    void lightsChanged(bool hadLights) override;
    detail::GLObjectList glObjects() const;

    struct Properties
    {
        OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(OSGSHADERFX_PROPERTY_MEMBER)
    } _properties; ///< the values of the table's rows
    osg::ref_ptr<osg::Image> _lookupImage;
    osg::ref_ptr<osg::Image> _tangentMap;
    osg::ref_ptr<osg::Image> _diffuseMap;
    osg::ref_ptr<osg::Image> _specularMap;
    osg::ref_ptr<osg::Image> _hairShiftMap;
    osg::ref_ptr<osg::Image> _anisotropyTexture;

    // Derived state, rebuilt from the above; never serialized.
    mutable OpenThreads::Mutex _rebuildMutex;
    mutable std::atomic<bool> _cycleReported{false};
    mutable std::atomic<bool> _cycleMet{false}; ///< a traversal or bound reached the effect from below itself
    bool _stateDirty = true;
    bool _tableDirty = true;
    bool _tangentsDirty = true;                 ///< children or tangent properties changed since the last preparation
    osg::ref_ptr<osg::StateSet> _effectState;   ///< pushed in cull in every context, both GL modes
    osg::ref_ptr<osg::StateSet> _aliasingState; ///< pushed after it in contexts with aliasing
    osg::ref_ptr<osg::StateSet> _childTextureState; ///< pushed after it with UseChildTexture: a white texel on unit 0
    osg::ref_ptr<osg::StateSet> _textureAboveState; ///< the same without the texel, under a unit-0 texture set above
    osg::ref_ptr<osg::Program> _program;
    osg::ref_ptr<osg::Image> _generatedTable;
    osg::ref_ptr<osg::Texture2D> _tableTexture;
    std::unique_ptr<detail::TextureUnitUse> _childUnits; ///< the units the children's own StateSets take
    std::unique_ptr<detail::TextureUnitUse> _takenUnits; ///< those and the state's above at the last cull
    std::array<int, 5> _units{{-1, -1, -1, -1, -1}};     ///< table, diffuse, specular, tangent, model map; -1: none
    mutable std::atomic<bool> _unitsRefused{false};
    std::unique_ptr<detail::FogStates> _fog;             ///< the scene's fog above the effect
    std::unique_ptr<detail::ShadowStates> _shadow;       ///< the shadows received above the effect
    std::unique_ptr<detail::FlattenGuard> _flattenGuard; ///< keeps the static transforms above
    /// @endcond
};

} // namespace osgShaderFX

#endif
