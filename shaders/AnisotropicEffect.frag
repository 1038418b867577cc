// Stage: fragment, osgShaderFX::AnisotropicEffect (after AnisotropicEffect.glsl).
// Inputs: eye-space position, normal and tangents, or per-vertex lookup coordinates; texture coordinate 0.
// Uniforms: sfx_ambient, sfx_diffuse, sfx_specular (k_a I_a, k_d, k_s), sfx_exponent, sfx_table,
// sfx_tableSize, sfx_diffuseMap, sfx_specularMap, sfx_tangentMap.
// Outputs: gl_FragColor = ambient + sum over lights (k_d I_d L.N' + k_s I_s max(V.R', 0)^n), alpha of k_d.
uniform vec4 sfx_ambient;
uniform vec4 sfx_diffuse;
uniform vec4 sfx_specular;
uniform float sfx_exponent;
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

#ifdef SFX_ANISO_TEXCOORD
in vec2 sfx_texCoord;
#endif
#ifdef SFX_ANISO_PER_VERTEX
in vec2 sfx_lookup[SFX_ANISO_LIGHT_COUNT];
#else
in vec3 sfx_eyePosition;
in vec3 sfx_eyeNormal;
in vec3 sfx_eyeTangent;
#ifdef SFX_ANISO_TANGENT_MAP
uniform sampler2D sfx_tangentMap;
in vec3 sfx_objectToEye0;
in vec3 sfx_objectToEye1;
in vec3 sfx_objectToEye2;
#endif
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
// The part of t across n, unit length; zero when t is (nearly) along n or zero.
vec3 sfx_anisoAcross(vec3 t, vec3 n)
{
    vec3 across = t - n * dot(n, t);
    float len2 = dot(across, across);
    return len2 > 1e-10 * max(dot(t, t), 1e-30) && len2 > 1e-30 ? across * inversesqrt(len2) : vec3(0.0);
}

// The strand tangent: the chosen source (the vertex stage already fell back from an
// unusable attribute to the procedural direction) re-orthogonalised against N, then the
// procedural direction for an unusable tangent map texel, then a stable basis vector.
vec3 sfx_anisoTangent(vec3 n)
{
#ifdef SFX_ANISO_TANGENT_MAP
    vec3 objectTangent = texture(sfx_tangentMap, sfx_texCoord).rgb * 2.0 - 1.0;
    vec3 t = sfx_anisoAcross(mat3(sfx_objectToEye0, sfx_objectToEye1, sfx_objectToEye2) * objectTangent, n);
    if (dot(t, t) < 0.5) t = sfx_anisoAcross(sfx_eyeTangent, n);
#else
    vec3 t = sfx_anisoAcross(sfx_eyeTangent, n);
#endif
    if (dot(t, t) < 0.5)
    {
        vec3 axis = abs(n.x) < 0.57735 ? vec3(1.0, 0.0, 0.0) : (abs(n.y) < 0.57735 ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
        t = sfx_safeNormalize(cross(n, axis));
    }
    return t;
}
#endif

void main()
{
    vec4 kd = sfx_diffuse;
    vec3 ks = sfx_specular.rgb;
#ifdef SFX_ANISO_DIFFUSE_MAP
    kd *= texture(sfx_diffuseMap, sfx_texCoord);
#endif
#ifdef SFX_ANISO_SPECULAR_MAP
    ks *= texture(sfx_specularMap, sfx_texCoord).a;
#endif

    vec3 color = sfx_ambient.rgb;
#ifdef SFX_ANISO_PER_VERTEX
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        vec4 terms = sfx_anisoTable(sfx_lookup[i] * 0.5 + 0.5);
        color += kd.rgb * sfx_anisoLightDiffuse(i) * terms.rgb + ks * sfx_anisoLightSpecular(i) * terms.a;
    }
#else
    vec3 n = sfx_safeNormalize(sfx_eyeNormal);
    vec3 t = sfx_anisoTangent(n);
    vec3 v = sfx_safeNormalize(-sfx_eyePosition);
    float vt = sfx_clampedDot(v, t);
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        float lt = sfx_clampedDot(sfx_anisoLightVector(i, sfx_eyePosition), t);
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
        color += kd.rgb * sfx_anisoLightDiffuse(i) * diffuseTerm + ks * sfx_anisoLightSpecular(i) * specularTerm;
    }
#endif
    gl_FragColor = vec4(color, kd.a);
}
