  // sdfShadeImpl.glsl -- SDFTrace normal and colour at the traced hit.
  //
  // Fills: the Normal Impl tag of vtkPolyDataFS.glsl (after VTK's colour code, before its light code).
  // Inputs: sdfHitMC, sdfEpsMC, sdfSteps from sdfTraceImpl.glsl; ambientColor,
  // diffuseColor from VTK's colour code. Outputs: normalVCVSOutput for VTK's lights,
  // colours replaced in per-node, step-count and distance colouring modes, and
  // sdfNormalMC for shadows and ambient occlusion.
  vec3 sdfNormalMCv = sdfNormalMC(sdfHitMC, max(sdfEpsMC, 1e-6 * sdfSceneScale));
  vec3 normalVCVSOutput = normalize((vec4(sdfNormalMCv, 0.0) * sdfVCMC).xyz);
  // A translucency layer may face away (a sphere's back), as a mesh's back faces do, which
  // VTK turns toward the viewer; vtkSDFRenderPasses fills this tag in those passes.
  //SDF::LayerNormal::Impl
  if (sdfColorMode == 1)
  {
    vec3 sdfC = sdfMapc(sdfHitMC).yzw;
    ambientColor = ambientIntensity * sdfC;
    diffuseColor = diffuseIntensity * sdfC;
  }
  else if (sdfColorMode == 2)
  {
    vec3 sdfC = sdfLookup(float(sdfSteps));
    ambientColor = ambientIntensity * sdfC;
    diffuseColor = diffuseIntensity * sdfC;
  }
  else if (sdfColorMode == 3)
  {
    vec3 sdfC = sdfLookup(sdfColorField(sdfHitMC));
    ambientColor = ambientIntensity * sdfC;
    diffuseColor = diffuseIntensity * sdfC;
  }
  float sdfShadowFactor = 1.0;
