// Stage: vertex, osgShaderFX::AnisotropicEffect (after AnisotropicEffect.glsl).
// Inputs: sfx_Vertex, sfx_Normal, sfx_MultiTexCoord0, sfx_Tangent (generic attribute, object space).
// Uniforms: sfx_proceduralAxis, sfx_proceduralCenter (object space), sfx_exponent (per-vertex).
// Outputs: eye-space position, normal and tangents for the fragment stage, or per-vertex lookup coordinates.
in vec3 sfx_Tangent;
uniform vec3 sfx_proceduralAxis;
uniform vec3 sfx_proceduralCenter;

#ifdef SFX_ANISO_TEXCOORD
out vec2 sfx_texCoord;
#endif
#ifdef SFX_ANISO_PER_VERTEX
out vec2 sfx_lookup[SFX_ANISO_LIGHT_COUNT]; // (L.N, N.H) per light
#else
out vec3 sfx_eyePosition;
out vec3 sfx_eyeNormal;
out vec3 sfx_eyeTangent; // the attribute's, or the procedural one where it is zero or NaN
#ifdef SFX_ANISO_TANGENT_MAP
out vec3 sfx_objectToEye0;
out vec3 sfx_objectToEye1;
out vec3 sfx_objectToEye2;
#endif
#endif

void main()
{
    vec4 eye = sfx_ModelViewMatrix * sfx_Vertex;
    vec3 eyePosition = eye.xyz / eye.w;
    vec3 eyeNormal = sfx_NormalMatrix * sfx_Normal;
#ifdef SFX_ANISO_TEXCOORD
    sfx_texCoord = sfx_MultiTexCoord0.xy;
#endif

#ifdef SFX_ANISO_PER_VERTEX
    vec3 n = sfx_safeNormalize(eyeNormal);
    vec3 v = sfx_safeNormalize(-eyePosition);
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        vec3 l = sfx_anisoLightVector(i, eyePosition);
        vec3 h = sfx_safeNormalize(l + v);
        sfx_lookup[i] = vec2(sfx_clampedDot(l, n), sfx_clampedDot(n, h));
    }
#else
    mat3 objectToEye = mat3(sfx_ModelViewMatrix);
    sfx_eyePosition = eyePosition;
    sfx_eyeNormal = eyeNormal;
    vec3 radial = sfx_Vertex.xyz / sfx_Vertex.w - sfx_proceduralCenter;
    vec3 tangent = cross(sfx_proceduralAxis, radial);
#if !defined(SFX_ANISO_TANGENT_PROCEDURAL) && !defined(SFX_ANISO_TANGENT_MAP)
    // The attribute where it is usable; a NaN fails every comparison. Zero
    // (no attribute bound) or NaN falls back to the procedural direction.
    float length2 = dot(sfx_Tangent, sfx_Tangent);
    if (length2 > 1e-20 && length2 < 1e30) tangent = sfx_Tangent;
#endif
    sfx_eyeTangent = objectToEye * tangent;
#ifdef SFX_ANISO_TANGENT_MAP
    sfx_objectToEye0 = objectToEye[0];
    sfx_objectToEye1 = objectToEye[1];
    sfx_objectToEye2 = objectToEye[2];
#endif
#endif
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
