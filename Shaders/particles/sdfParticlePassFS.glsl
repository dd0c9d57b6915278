// sdfParticlePassFS.glsl -- SDFTrace particle step: the fragment shader of one ping-pong
// pass.
//
// Drawn by vtkSDFParticleGPUSimulator as a full-screen quad (vtkOpenGLQuadHelper) into a
// framebuffer object whose two colour attachments are the "write" set of textures; one
// fragment is one ball. Two builds, twice per step: with SDF_PARTICLE_FREE_PASS defined it
// moves the balls that touch nothing (sdfParticleFreeStep, at most one SDF evaluation per
// sub-step) and writes depth 0 for them, 1 for the others; then the full step is drawn at
// depth 0.5 with the depth test GL_LESS, so the early depth test leaves the finished balls
// alone. llvmpipe runs the fragments of a block in SIMD lanes and executes every branch
// that any lane takes, so the tracing code costs only in blocks where a ball needs it.
// Fills: the SDF Scene Dec tag with vtkSDFGLSLWriter's source (uniform sdfP[], the shared
// library, `float sdfMap(vec3 p)`) and the SDF ParticleStep Dec tag with
// sdfParticleStep.glsl; VTK's System and Output Dec tags are filled by its shader cache.
// Inputs: the "read" set, sdfParticlePositionRadius (xyz centre, w radius) and
// sdfParticleVelocity (xyz velocity, w clearance bound), RGBA32F, one ball per texel; the step's
// parameters as uniforms.
// Outputs: gl_FragData[0] the new centre and radius, gl_FragData[1] the new velocity
// and clearance bound; the free pass also gl_FragDepth (0: done, 1: needs the full step).

//VTK::System::Dec
//SDF::PassMode::Dec
//VTK::Output::Dec

// From VTK's full-screen quad vertex shader: (i + 0.5) / width at the centre of texel i.
in vec2 texCoord;

uniform sampler2D sdfParticlePositionRadius;
uniform sampler2D sdfParticleVelocity;
uniform vec3 sdfParticleGravity;
uniform float sdfParticleTimeStep;
uniform float sdfParticleRestitution;
uniform float sdfParticleFriction;
uniform float sdfParticleDamping;
uniform float sdfParticleInvLipschitz;
uniform int sdfParticlePushOutIterations;
uniform int sdfParticleSubSteps;
uniform int sdfParticleSDFChanged;

//SDF::Scene::Dec

//SDF::ParticleStep::Dec

void main()
{
  // Exact texel fetches, no filtering: texCoord * size is the texel index plus one half.
  ivec2 texel = ivec2(texCoord * vec2(textureSize(sdfParticlePositionRadius, 0)));
  vec4 pr = texelFetch(sdfParticlePositionRadius, texel, 0);
  vec4 vs = texelFetch(sdfParticleVelocity, texel, 0);

  SDFParticle b;
  b.Position = pr.xyz;
  b.Radius = pr.w;
  b.Velocity = vs.xyz;
  b.Spare = vs.w;

  SDFParticleParameters k;
  k.Gravity = sdfParticleGravity;
  k.TimeStep = sdfParticleTimeStep;
  k.Restitution = sdfParticleRestitution;
  k.Friction = sdfParticleFriction;
  k.Damping = sdfParticleDamping;
  k.InvLipschitz = sdfParticleInvLipschitz;
  k.PushOutIterations = sdfParticlePushOutIterations;
  k.SubSteps = sdfParticleSubSteps;
  k.SDFChanged = sdfParticleSDFChanged;

#ifdef SDF_PARTICLE_FREE_PASS
  // The simulator's sub-step count as a constant, so the loop unrolls.
  k.SubSteps = SDF_PARTICLE_SUBSTEPS;
  SDFParticleFreeMove m = sdfParticleFreeStep(b, k);
  b = m.Ball;
  gl_FragDepth = m.Done ? 0.0 : 1.0;
#else
  b = sdfParticleStep(b, k);
#endif
  gl_FragData[0] = vec4(b.Position, b.Radius);
  gl_FragData[1] = vec4(b.Velocity, b.Spare);
}
