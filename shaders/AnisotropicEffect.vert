// Stage: vertex, osgShaderFX::AnisotropicEffect (after MorphGeometry.glsl and AnisotropicEffect.glsl).
// Inputs: sfx_Vertex, sfx_Normal, sfx_MultiTexCoord0 (for the child texture generated instead under
// SFX_TEXGEN), sfx_Tangent (generic attribute, object space); a MorphGeometry drawn under the effect
// morphs vertex and normal first (sfx_morph).
// Uniforms: sfx_proceduralAxis, sfx_proceduralCenter (object space).
// Outputs: the eye-space position and the strand tangent across the normal, texture coordinate 0 in their
// fourth components (two vectors: on llvmpipe each output vector costs more than its components); with a
// tangent map also the normal and the object-to-eye matrix; per vertex, the lookup coordinates.
in vec3 sfx_Tangent;
uniform vec3 sfx_proceduralAxis;
uniform vec3 sfx_proceduralCenter;

#ifdef SFX_ANISO_CHILD_TEXCOORD
out vec2 sfx_childTexCoord;
#endif
#ifdef SFX_ANISO_PER_VERTEX
out vec4 sfx_lookup[SFX_ANISO_PACKED]; // (L.N, N.H) of lights 2k and 2k + 1; the texture coordinate last
#else
out vec4 sfx_positionS; // eye-space position; texture coordinate s
out vec4 sfx_tangentT;  // the strand tangent, eye space, across the normal; texture coordinate t
#ifdef SFX_ANISO_NORMAL
out vec3 sfx_eyeNormal;
#endif
#ifdef SFX_ANISO_TANGENT_MAP
out vec3 sfx_objectToEye0;
out vec3 sfx_objectToEye1;
out vec3 sfx_objectToEye2;
#endif
#endif

// The part of t across n, at t's own length, so a tangent field that is linear over a triangle (the
// procedural one, an attribute) interpolates as it is; zero when t is (nearly) along n or zero.
vec3 sfx_anisoAcross(vec3 t, vec3 n)
{
    vec3 across = t - n * dot(n, t);
    float len2 = dot(across, across);
    return len2 > 1e-10 * max(dot(t, t), 1e-30) && len2 > 1e-30 ? across : vec3(0.0);
}

void main()
{
    vec4 vertex = sfx_Vertex;
    vec3 normal = sfx_Normal;
    sfx_morph(vertex, normal);

    vec4 eye = sfx_ModelViewMatrix * vertex;
    vec3 eyePosition = eye.xyz / eye.w;
    vec3 n = sfx_safeNormalize(sfx_NormalMatrix * normal);
#ifdef SFX_ANISO_TEXCOORD
    vec2 texCoord = sfx_MultiTexCoord0.xy;
#else
    vec2 texCoord = vec2(0.0);
#endif
#ifdef SFX_ANISO_CHILD_TEXTURE
    // Generated under an osg::TexGen on unit 0 (the prelude's sfx_texCoord0Of: SFX_TEXGEN, set above the
    // effect or marked on the child's StateSet that holds it), then through unit 0's osg::TexMat
    // (gl_TextureMatrix in both GL modes).
    vec4 childCoord = gl_TextureMatrix[0] * sfx_texCoord0Of(vertex, eyePosition, n);
#ifdef SFX_ANISO_CHILD_TEXCOORD
    sfx_childTexCoord = childCoord.xy / childCoord.w;
#else
    texCoord = childCoord.xy / childCoord.w;
#endif
#endif

#ifdef SFX_ANISO_PER_VERTEX
    vec3 v = sfx_safeNormalize(-eyePosition);
    vec2 lookup[2 * SFX_ANISO_PACKED];
    for (int i = 0; i < 2 * SFX_ANISO_PACKED; ++i) lookup[i] = texCoord; // after the lights: the texture coordinate
    for (int i = 0; i < SFX_ANISO_LIGHT_COUNT; ++i)
    {
        vec3 l = sfx_anisoLightVector(i, eyePosition);
        vec3 h = sfx_safeNormalize(l + v);
        lookup[i] = vec2(sfx_clampedDot(l, n), sfx_clampedDot(n, h));
    }
    for (int k = 0; k < SFX_ANISO_PACKED; ++k) sfx_lookup[k] = vec4(lookup[2 * k], lookup[2 * k + 1]);
#else
    mat3 objectToEye = mat3(sfx_ModelViewMatrix);
    vec3 radial = vertex.xyz / vertex.w - sfx_proceduralCenter;
    vec3 tangent = cross(sfx_proceduralAxis, radial);
#if !defined(SFX_ANISO_TANGENT_PROCEDURAL) && !defined(SFX_ANISO_TANGENT_MAP)
    // The attribute where it is usable; a NaN fails every comparison. Zero
    // (no attribute bound) or NaN falls back to the procedural direction.
    float length2 = dot(sfx_Tangent, sfx_Tangent);
    if (length2 > 1e-20 && length2 < 1e30) tangent = sfx_Tangent;
#endif
    // Made perpendicular to the normal here, so the fragment stage needs no normal: the strand model
    // reads only T, L and V. A tangent along the normal takes a stable basis vector across it.
    vec3 t = sfx_anisoAcross(objectToEye * tangent, n);
    if (dot(t, t) == 0.0)
    {
        vec3 axis = abs(n.x) < 0.57735 ? vec3(1.0, 0.0, 0.0) : (abs(n.y) < 0.57735 ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
        t = sfx_safeNormalize(cross(n, axis));
    }
    sfx_positionS = vec4(eyePosition, texCoord.x);
    sfx_tangentT = vec4(t, texCoord.y);
#ifdef SFX_ANISO_NORMAL
    sfx_eyeNormal = n;
#endif
#ifdef SFX_ANISO_TANGENT_MAP
    sfx_objectToEye0 = objectToEye[0];
    sfx_objectToEye1 = objectToEye[1];
    sfx_objectToEye2 = objectToEye[2];
#endif
#endif
#ifdef SFX_FOG
    sfx_fogCoord = sfx_fogCoordinateOf(eyePosition);
#endif
    sfx_shadowCoordinates(eyePosition);
    // Always: a child's own osg::ClipNode below the effect turns clip planes on where the effect cannot see.
    gl_ClipVertex = eye;
    gl_Position = sfx_ModelViewProjectionMatrix * vertex;
}
