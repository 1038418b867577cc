// Stage: vertex, osgShaderFX::MorphGeometry's own look (after MorphGeometry.glsl), used where no program
// above the geometry takes it over: the morph, then the lighting OSG's fixed function does per vertex, so
// a morph looks like the model it was made from (its osg::Material, colours, texture and lights).
// Inputs: sfx_Vertex, sfx_Normal, sfx_Color, sfx_MultiTexCoord0. Uniforms: compatibility mode reads
// gl_FrontMaterial, gl_BackMaterial, gl_LightModel and gl_LightSource[n] (the state OSG applied);
// SFX_ALIASING reads the material and the lights given to the geometry from sfx_ uniforms.
// Defines (set by MorphGeometry from the state it is drawn in): SFX_MORPH_LIGHTING, SFX_MORPH_LIGHT_COUNT,
// SFX_MORPH_LIGHT_NUMBERS, SFX_MORPH_LIGHT_KINDS, SFX_MORPH_COLOR_MATERIAL (1 ambient, 2 diffuse, 3 specular, 4 emission,
// 5 ambient and diffuse), SFX_MORPH_TWO_SIDED, SFX_MORPH_LOCAL_VIEWER and SFX_MORPH_SEPARATE_SPECULAR
// (osg::LightModel's local viewer and SEPARATE_SPECULAR_COLOR), SFX_MORPH_TEXTURE, SFX_MORPH_VERTEX_COLORS.
// Outputs: the lit colour of each side (the specular apart, as the secondary colour, under
// SFX_MORPH_SEPARATE_SPECULAR), the texture coordinate. Tests only, never set by the library:
// SFX_MORPH_DEBUG_POSITIONS (or _NORMALS) draws vertex v as a point at pixel v carrying its morphed
// position (or object-space normal).
#pragma import_defines(SFX_ALIASING, SFX_MORPH_LIGHTING, SFX_MORPH_LIGHT_COUNT, SFX_MORPH_LIGHT_NUMBERS, SFX_MORPH_LIGHT_KINDS, SFX_MORPH_COLOR_MATERIAL, SFX_MORPH_TWO_SIDED, SFX_MORPH_LOCAL_VIEWER, SFX_MORPH_SEPARATE_SPECULAR, SFX_MORPH_TEXTURE, SFX_MORPH_VERTEX_COLORS, SFX_MORPH_DEBUG_POSITIONS, SFX_MORPH_DEBUG_NORMALS)

#ifndef SFX_MORPH_LIGHT_COUNT
#define SFX_MORPH_LIGHT_COUNT 1
#endif
#ifndef SFX_MORPH_LIGHT_NUMBERS
#define SFX_MORPH_LIGHT_NUMBERS 0
#endif
#ifndef SFX_MORPH_COLOR_MATERIAL
#define SFX_MORPH_COLOR_MATERIAL 0
#endif
// Lighting on with no light on: the arrays keep one unused slot (GLSL has no empty arrays).
#if SFX_MORPH_LIGHT_COUNT > 0
#define SFX_MORPH_LIGHT_SLOTS SFX_MORPH_LIGHT_COUNT
#else
#define SFX_MORPH_LIGHT_SLOTS 1
#endif

// Each light's parts, one number per light of the list: 1 a position (a point or spot light), 2 a cone
// (a spot light), 4 a specular term (the light's and a material's specular colour both not black); 7,
// every part, where the define is absent.
#ifdef SFX_MORPH_LIGHT_KINDS
const int sfx_morphLightKinds[SFX_MORPH_LIGHT_SLOTS] = int[SFX_MORPH_LIGHT_SLOTS](SFX_MORPH_LIGHT_KINDS);
int sfx_morphLightKind(int i)
{
    return sfx_morphLightKinds[i];
}
#else
int sfx_morphLightKind(int i)
{
    return 7;
}
#endif

#if defined(SFX_MORPH_DEBUG_POSITIONS) || defined(SFX_MORPH_DEBUG_NORMALS)
#define SFX_MORPH_DEBUG
uniform ivec2 sfx_debugSize;
out vec3 sfx_debugValue;
#endif

out vec4 sfx_frontColor;
#ifdef SFX_MORPH_TWO_SIDED
out vec4 sfx_backColor;
#endif
#ifdef SFX_MORPH_SEPARATE_SPECULAR
out vec3 sfx_frontSpecular;
#ifdef SFX_MORPH_TWO_SIDED
out vec3 sfx_backSpecular;
#endif
#endif
#ifdef SFX_MORPH_TEXTURE
out vec2 sfx_texCoord;
#endif

struct SfxMaterial
{
    vec4 emission, ambient, diffuse, specular;
    float shininess;
};

#ifdef SFX_ALIASING
// [0] front, [1] back: emission, ambient, diffuse, specular; shininess.
uniform vec4 sfx_material[8];
uniform float sfx_materialShininess[2];
uniform vec4 sfx_sceneAmbient;
uniform mat4 osg_ViewMatrix;
uniform vec4 sfx_lightPosition[SFX_MORPH_LIGHT_SLOTS]; // w = 0: the direction towards the light
uniform vec4 sfx_lightAmbient[SFX_MORPH_LIGHT_SLOTS];
uniform vec4 sfx_lightDiffuse[SFX_MORPH_LIGHT_SLOTS];
uniform vec4 sfx_lightSpecular[SFX_MORPH_LIGHT_SLOTS];
uniform vec4 sfx_lightAttenuation[SFX_MORPH_LIGHT_SLOTS]; // constant, linear, quadratic
uniform vec4 sfx_lightSpot[SFX_MORPH_LIGHT_SLOTS];        // direction (world or eye, as the position), cos(cutoff)
uniform float sfx_lightSpotExponent[SFX_MORPH_LIGHT_SLOTS];
uniform float sfx_lightEyeSpace[SFX_MORPH_LIGHT_SLOTS];   // 1: position and direction given in eye space

SfxMaterial sfx_morphMaterial(int side)
{
    return SfxMaterial(sfx_material[4 * side], sfx_material[4 * side + 1], sfx_material[4 * side + 2],
                       sfx_material[4 * side + 3], sfx_materialShininess[side]);
}
#else
const int sfx_morphLightNumber[SFX_MORPH_LIGHT_SLOTS] = int[SFX_MORPH_LIGHT_SLOTS](SFX_MORPH_LIGHT_NUMBERS);

SfxMaterial sfx_morphMaterial(int side)
{
    if (side == 0)
        return SfxMaterial(gl_FrontMaterial.emission, gl_FrontMaterial.ambient, gl_FrontMaterial.diffuse,
                           gl_FrontMaterial.specular, gl_FrontMaterial.shininess);
    return SfxMaterial(gl_BackMaterial.emission, gl_BackMaterial.ambient, gl_BackMaterial.diffuse,
                       gl_BackMaterial.specular, gl_BackMaterial.shininess);
}
#endif

#ifdef SFX_MORPH_LIGHTING
// One light's share at eye-space point p with unit normal n (OpenGL 2.1, section 2.14.1; the viewer at
// infinity, as OSG's LightModel has it by default, or at the eye under SFX_MORPH_LOCAL_VIEWER): the
// ambient and diffuse terms returned, the specular one added to `specular`.
vec4 sfx_morphLight(int i, SfxMaterial m, vec3 p, vec3 n, inout vec4 specular)
{
#ifdef SFX_ALIASING
    bool eye = sfx_lightEyeSpace[i] > 0.5;
    vec4 position = eye ? sfx_lightPosition[i] : osg_ViewMatrix * sfx_lightPosition[i];
    vec3 spotDirection = eye ? sfx_lightSpot[i].xyz : mat3(osg_ViewMatrix) * sfx_lightSpot[i].xyz;
    float cosCutoff = sfx_lightSpot[i].w, spotExponent = sfx_lightSpotExponent[i];
    vec3 attenuation = sfx_lightAttenuation[i].xyz;
    vec4 la = sfx_lightAmbient[i], ld = sfx_lightDiffuse[i], ls = sfx_lightSpecular[i];
#else
    int k = sfx_morphLightNumber[i];
    vec4 position = gl_LightSource[k].position;
    vec3 spotDirection = gl_LightSource[k].spotDirection;
    float cosCutoff = gl_LightSource[k].spotCosCutoff, spotExponent = gl_LightSource[k].spotExponent;
    vec3 attenuation = vec3(gl_LightSource[k].constantAttenuation, gl_LightSource[k].linearAttenuation,
                            gl_LightSource[k].quadraticAttenuation);
    vec4 la = gl_LightSource[k].ambient, ld = gl_LightSource[k].diffuse, ls = gl_LightSource[k].specular;
#endif
    // What this light can have (SFX_MORPH_LIGHT_KINDS, from the lights OSG applies): the parts it cannot
    // are left out when the shader is built, since llvmpipe would run both sides of a branch on them.
    int kind = sfx_morphLightKind(i);
    vec3 l = sfx_safeNormalize(position.xyz);
    float factor = 1.0;
    if ((kind & 1) != 0 && position.w != 0.0)
    {
        vec3 towards = position.xyz / position.w - p;
        float d = length(towards);
        l = towards / max(d, 1e-30);
        factor = 1.0 / max(attenuation.x + attenuation.y * d + attenuation.z * d * d, 1e-30);
    }
    // A spot light (cutoff short of 180 degrees): nothing outside its cone.
    if ((kind & 2) != 0 && cosCutoff > -0.99999)
    {
        float cosAngle = dot(-l, sfx_safeNormalize(spotDirection));
        factor *= cosAngle >= cosCutoff ? sfx_safePow(cosAngle, spotExponent) : 0.0;
    }
    float nl = dot(n, l);
#ifdef SFX_MORPH_LOCAL_VIEWER
    vec3 toEye = sfx_safeNormalize(-p);
#else
    vec3 toEye = vec3(0.0, 0.0, 1.0);
#endif
    if ((kind & 4) != 0 && nl > 0.0)
        specular += factor * sfx_safePow(max(dot(n, sfx_safeNormalize(l + toEye)), 0.0), m.shininess) * m.specular * ls;
    return factor * (m.ambient * la + max(nl, 0.0) * m.diffuse * ld);
}
#endif

// The colour of one side: emission, the scene's ambient and every light's share, clamped as fixed
// function clamps vertex colours; alpha the diffuse material's. `color` is the vertex colour. The lights'
// specular terms in it, or under SFX_MORPH_SEPARATE_SPECULAR apart in `secondary` (clamped too), which
// fixed function adds after texturing.
vec4 sfx_morphShade(int side, vec3 p, vec3 n, vec4 color, out vec3 secondary)
{
    secondary = vec3(0.0);
#ifdef SFX_MORPH_LIGHTING
    SfxMaterial m = sfx_morphMaterial(side);
    // glColorMaterial: the vertex colour stands in for the chosen components.
#if SFX_MORPH_COLOR_MATERIAL == 1 || SFX_MORPH_COLOR_MATERIAL == 5
    m.ambient = color;
#endif
#if SFX_MORPH_COLOR_MATERIAL == 2 || SFX_MORPH_COLOR_MATERIAL == 5
    m.diffuse = color;
#endif
#if SFX_MORPH_COLOR_MATERIAL == 3
    m.specular = color;
#endif
#if SFX_MORPH_COLOR_MATERIAL == 4
    m.emission = color;
#endif
#ifdef SFX_ALIASING
    vec4 c = m.emission + m.ambient * sfx_sceneAmbient;
#else
    vec4 c = m.emission + m.ambient * gl_LightModel.ambient;
#endif
    vec4 specular = vec4(0.0);
    for (int i = 0; i < SFX_MORPH_LIGHT_COUNT; ++i) c += sfx_morphLight(i, m, p, n, specular);
#ifdef SFX_MORPH_SEPARATE_SPECULAR
    secondary = clamp(specular.rgb, 0.0, 1.0);
#else
    c += specular;
#endif
    return vec4(clamp(c.rgb, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));
#else
    return clamp(color, 0.0, 1.0);
#endif
}

void main()
{
    vec4 vertex = sfx_Vertex;
    vec3 normal = sfx_Normal;
    sfx_morph(vertex, normal);

#ifdef SFX_MORPH_VERTEX_COLORS
    vec4 color = sfx_Color;
#elif SFX_MORPH_COLOR_MATERIAL == 1
    vec4 color = sfx_morphMaterial(0).ambient;
#elif SFX_MORPH_COLOR_MATERIAL == 3
    vec4 color = sfx_morphMaterial(0).specular;
#elif SFX_MORPH_COLOR_MATERIAL == 4
    vec4 color = sfx_morphMaterial(0).emission;
#elif SFX_MORPH_COLOR_MATERIAL != 0
    vec4 color = sfx_morphMaterial(0).diffuse; // what osg::Material makes the current colour
#else
    vec4 color = vec4(1.0);
#endif
    vec4 eye = sfx_ModelViewMatrix * vertex;
    vec3 p = eye.xyz / eye.w;
    vec3 n = sfx_safeNormalize(sfx_NormalMatrix * normal);
    vec3 secondary;
    sfx_frontColor = sfx_morphShade(0, p, n, color, secondary);
#ifdef SFX_MORPH_SEPARATE_SPECULAR
    sfx_frontSpecular = secondary;
#endif
#ifdef SFX_FOG
    sfx_fogCoord = sfx_fogCoordinateOf(p);
#endif
    sfx_shadowCoordinates(p);
    sfx_clip(eye);
#ifdef SFX_MORPH_TWO_SIDED
    sfx_backColor = sfx_morphShade(1, p, -n, color, secondary);
#ifdef SFX_MORPH_SEPARATE_SPECULAR
    sfx_backSpecular = secondary;
#endif
#endif
#ifdef SFX_MORPH_TEXTURE
    // Generated under an osg::TexGen on unit 0 (the prelude's sfx_texCoord0Of), then through unit 0's
    // osg::TexMat: gl_TextureMatrix in both GL modes (OSG's GL2 build applies TexMat through glLoadMatrix).
    vec4 texCoord = gl_TextureMatrix[0] * sfx_texCoord0Of(vertex, p, n);
    sfx_texCoord = texCoord.xy / texCoord.w;
#endif

#ifdef SFX_MORPH_DEBUG
#ifdef SFX_MORPH_DEBUG_NORMALS
    sfx_debugValue = normal;
#else
    sfx_debugValue = vertex.xyz;
#endif
    vec2 pixel = vec2(gl_VertexID % sfx_debugSize.x, gl_VertexID / sfx_debugSize.x) + 0.5;
    gl_Position = vec4(pixel / vec2(sfx_debugSize) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = sfx_ModelViewProjectionMatrix * vertex;
#endif
}
