// Stage: fragment, osgShaderFX::AnisotropicEffect (after AnisotropicEffect.glsl).
// Inputs: the eye-space position and strand tangent (texture coordinate 0 in their fourth components), or
// per-vertex lookup coordinates. Uniforms: sfx_ambient, sfx_diffuse, sfx_specular (k_a I_a, k_d, k_s, or
// gl_FrontMaterial with SFX_ANISO_CHILD_MATERIAL), sfx_exponent, sfx_table, sfx_tableSize, sfx_diffuseMap,
// sfx_specularMap, sfx_tangentMap, sfx_childTexture (unit 0: the children's texture, white where none).
// Outputs: gl_FragColor = ambient + sum over lights (k_d I_d L.N' + k_s I_s max(V.R', 0)^n), alpha of k_d,
// shadowed and fogged (after Shadow.glsl and Fog.glsl); with another model (SFX_ANISO_HAIR, _GGX, _WARD:
// AnisotropicEffectModels.glsl, the normal sfx_eyeNormal and its map sfx_modelMap) ambient + sum over lights
// (k_d I_d diffuse + I_s specular) of that model's terms.
uniform vec4 sfx_ambient;
uniform vec4 sfx_diffuse;
uniform vec4 sfx_specular;
uniform float sfx_exponent;
uniform float sfx_opacity;
#if defined(SFX_ANISO_LOOKUP) || defined(SFX_ANISO_PER_VERTEX)
uniform sampler2D sfx_table;
uniform float sfx_tableSize;
#endif
#ifdef SFX_ANISO_DIFFUSE_MAP
uniform sampler2D sfx_diffuseMap;
#endif
#ifdef SFX_ANISO_SPECULAR_MAP
uniform sampler2D sfx_specularMap;
#endif
#ifdef SFX_ANISO_CHILD_TEXTURE
uniform sampler2D sfx_childTexture;
#endif
#ifdef SFX_ANISO_CHILD_TEXCOORD
in vec2 sfx_childTexCoord;
#endif

#ifdef SFX_ANISO_PER_VERTEX
in vec4 sfx_lookup[SFX_ANISO_PACKED];

// Entry i of the packed lookup coordinates: light i's (L.N, N.H), or at SFX_ANISO_LIGHT_COUNT the
// texture coordinate.
vec2 sfx_lookupOf(int i)
{
    vec4 pair = sfx_lookup[i / 2];
    return i % 2 == 0 ? pair.xy : pair.zw;
}
#else
in vec4 sfx_positionS;
in vec4 sfx_tangentT;
#ifdef SFX_ANISO_NORMAL
in vec3 sfx_eyeNormal;
#endif
#ifdef SFX_ANISO_MODEL_MAP
uniform sampler2D sfx_modelMap; // HAIR: R the shift + 0.5, G the noise; GGX: RG the direction, B the strength
#endif
#ifdef SFX_ANISO_TANGENT_MAP
uniform sampler2D sfx_tangentMap;
in vec3 sfx_objectToEye0;
in vec3 sfx_objectToEye1;
in vec3 sfx_objectToEye2;
#endif
#endif

#ifdef SFX_ANISO_TEXCOORD
vec2 sfx_texCoordOf()
{
#ifdef SFX_ANISO_PER_VERTEX
    return sfx_lookupOf(SFX_ANISO_LIGHT_COUNT);
#else
    return vec2(sfx_positionS.w, sfx_tangentT.w);
#endif
}
#endif

#if defined(SFX_ANISO_LOOKUP) || defined(SFX_ANISO_PER_VERTEX)
// Texel-centred addressing: x in [0,1] reaches the centres of the first and last texels,
// where the table holds its exact samples.
vec4 sfx_anisoTable(vec2 x)
{
    vec2 st = (clamp(x, 0.0, 1.0) * (sfx_tableSize - 1.0) + 0.5) / sfx_tableSize;
    return texture(sfx_table, st);
}
#endif

#ifndef SFX_ANISO_PER_VERTEX
// The strand tangent: the vertex stage's (across the normal there), or a tangent map's texel made
// perpendicular to the normal, falling back to the vertex stage's where the texel is unusable.
vec3 sfx_anisoTangent()
{
    vec3 t = sfx_tangentT.xyz;
#ifdef SFX_ANISO_TANGENT_MAP
    vec3 n = sfx_safeNormalize(sfx_eyeNormal);
    vec3 mapped = mat3(sfx_objectToEye0, sfx_objectToEye1, sfx_objectToEye2) *
                  (texture(sfx_tangentMap, sfx_texCoordOf()).rgb * 2.0 - 1.0);
    vec3 across = mapped - n * dot(n, mapped);
    if (dot(across, across) > 1e-6 * max(dot(mapped, mapped), 1e-30)) t = across;
#endif
    // Where the vertices' tangents cancel, any direction will do.
    return dot(t, t) > 1e-30 ? t * inversesqrt(dot(t, t)) : vec3(1.0, 0.0, 0.0);
}
#endif

void main()
{
#ifdef SFX_ANISO_CHILD_MATERIAL
    vec4 kd = gl_FrontMaterial.diffuse;
    vec3 ks = gl_FrontMaterial.specular.rgb;
    vec3 color = gl_FrontLightModelProduct.sceneColor.rgb;
#else
    vec4 kd = sfx_diffuse;
    vec3 ks = sfx_specular.rgb;
    vec3 color = sfx_ambient.rgb;
#endif
#if defined(SFX_ANISO_CHILD_TEXCOORD)
    vec4 texel = texture(sfx_childTexture, sfx_childTexCoord);
#elif defined(SFX_ANISO_CHILD_TEXTURE)
    vec4 texel = texture(sfx_childTexture, sfx_texCoordOf());
#endif
#if defined(SFX_ANISO_CHILD_TEXTURE) && !defined(SFX_TEXENV)
    kd *= texel; // unit 0's osg::TexEnv MODULATE: the diffuse colour and alpha
#endif
#ifdef SFX_ANISO_DIFFUSE_MAP
    kd *= texture(sfx_diffuseMap, sfx_texCoordOf());
#endif
    float specularMask = 1.0;
#ifdef SFX_ANISO_SPECULAR_MAP
    specularMask = texture(sfx_specularMap, sfx_texCoordOf()).a;
    ks *= specularMask;
#endif

    vec3 unlit = color; // what a fragment in shadow keeps under ViewDependentShadowMap's shader
    vec3 specular = vec3(0.0);
#ifdef SFX_ANISO_PER_VERTEX
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        vec4 terms = sfx_anisoTable(sfx_lookupOf(i) * 0.5 + 0.5);
        color += kd.rgb * sfx_anisoLightDiffuse(i) * terms.rgb;
        specular += ks * sfx_anisoLightSpecular(i) * terms.a;
    }
#else
    vec3 position = sfx_positionS.xyz;
    vec3 t = sfx_anisoTangent();
    vec3 v = sfx_safeNormalize(-position);
#ifdef SFX_ANISO_SURFACE_MODEL
    // The models that read the surface: its normal (turned to the viewer on back faces) and a frame around it.
    vec3 n = sfx_safeNormalize(sfx_eyeNormal);
    if (!gl_FrontFacing) n = -n;
    if (dot(n, n) < 0.5) n = v; // a zero normal: lit as if facing the eye
    vec3 b;
    sfx_anisoFrame(n, t, t, b);
#ifdef SFX_ANISO_MODEL_MAP
    vec4 modelTexel = texture(sfx_modelMap, sfx_texCoordOf());
#endif
#if defined(SFX_ANISO_HAIR) && defined(SFX_ANISO_MODEL_MAP)
    float shiftOffset = modelTexel.r - 0.5, hairMask = mix(1.0, modelTexel.g, sfx_hair.w);
#elif defined(SFX_ANISO_HAIR)
    float shiftOffset = 0.0, hairMask = 1.0;
#endif
#ifdef SFX_ANISO_GGX
#ifdef SFX_ANISO_MODEL_MAP
    vec3 direction = vec3(modelTexel.rg * 2.0 - 1.0, modelTexel.b);
#else
    vec3 direction = vec3(1.0, 0.0, 1.0);
#endif
    vec2 dir;
    float strength;
    sfx_ggxDirection(direction, dir, strength);
    vec3 ta = normalize(dir.x * t + dir.y * b), ba = cross(n, ta);
#endif
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        vec3 l = sfx_anisoLightVector(i, position);
        vec3 diffuseTerm, specularTerm;
#if defined(SFX_ANISO_HAIR)
        sfx_hairTerms(n, t, l, v, ks, sfx_exponent, shiftOffset, hairMask * specularMask, diffuseTerm, specularTerm);
#elif defined(SFX_ANISO_GGX)
        sfx_ggxTerms(n, ta, ba, l, v, strength, kd.rgb, diffuseTerm, specularTerm);
        specularTerm *= specularMask;
#else
        sfx_wardTerms(n, t, b, l, v, ks, diffuseTerm, specularTerm);
#endif
        color += kd.rgb * sfx_anisoLightDiffuse(i) * diffuseTerm;
        specular += sfx_anisoLightSpecular(i) * specularTerm;
    }
#else
    float vt = sfx_clampedDot(v, t);
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        float lt = sfx_clampedDot(sfx_anisoLightVector(i, position), t);
#ifdef SFX_ANISO_LOOKUP
#ifdef SFX_ANISO_ANGLE
        vec4 terms = sfx_anisoTable(vec2(acos(lt), acos(vt)) * 0.3183098861837907);
#else
        vec4 terms = sfx_anisoTable(vec2(lt, vt) * 0.5 + 0.5);
#endif
        vec3 diffuseTerm = terms.rgb;
        float specularTerm = terms.a;
#else
        float sinL = sfx_safeSqrt(1.0 - lt * lt);
        float vr = sinL * sfx_safeSqrt(1.0 - vt * vt) - lt * vt;
        vec3 diffuseTerm = vec3(sinL);
        float specularTerm = sfx_safePow(vr, sfx_exponent);
#endif
        color += kd.rgb * sfx_anisoLightDiffuse(i) * diffuseTerm;
        specular += ks * sfx_anisoLightSpecular(i) * specularTerm;
    }
#endif
#endif
    vec4 lit = vec4(color, kd.a), shaded = vec4(unlit, kd.a);
#if defined(SFX_ANISO_CHILD_TEXTURE) && defined(SFX_TEXENV)
    // Unit 0's osg::TexEnv other than MODULATE (SFX_TEXENV, set above the effect or marked on the child's
    // StateSet that holds it) combines the texel with the lit colour, ambient and diffuse, as fixed function
    // does with a separate specular colour: the strand highlight is added after.
    lit = sfx_texEnv(SFX_TEXENV, lit, texel, gl_TextureEnvColor[0].rgb);
    shaded = sfx_texEnv(SFX_TEXENV, shaded, texel, gl_TextureEnvColor[0].rgb);
#endif
    lit = vec4(lit.rgb + specular, lit.a * sfx_opacity);
    // Shadow.glsl: the shadows received, then Fog.glsl: the scene's fog last.
    gl_FragColor = sfx_fog(sfx_shadowed(lit, vec4(shaded.rgb, lit.a)));
}
