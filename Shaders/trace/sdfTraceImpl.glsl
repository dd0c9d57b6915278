  // sdfTraceImpl.glsl -- SDFTrace sphere tracing of one fragment of the proxy box.
  //
  // Fills: the Depth Impl tag of vtkPolyDataFS.glsl. Inputs: vertexVC (the proxy fragment), cameraParallel,
  // the sdf* uniforms. Outputs: vertexVC moved to the hit, gl_FragDepth, and sdfHitMC,
  // sdfEpsMC, sdfSteps for the shading code; discards the fragment on a miss.
  vec3 sdfRayOriginVC = vec3(0.0);
  vec3 sdfRayDirVC = normalize(vertexVC.xyz);
  if (cameraParallel != 0)
  {
    sdfRayOriginVC = vec3(vertexVC.x, vertexVC.y, 0.0);
    sdfRayDirVC = vec3(0.0, 0.0, -1.0);
  }
  vec3 sdfRayOriginMC = (sdfVCMC * vec4(sdfRayOriginVC, 1.0)).xyz;
  vec3 sdfRayDir4 = (sdfVCMC * vec4(sdfRayDirVC, 0.0)).xyz;
  float sdfMCPerVC = length(sdfRayDir4);
  vec3 sdfRayDirMC = sdfRayDir4 / sdfMCPerVC;
  vec2 sdfBox = sdfBoxInterval(sdfRayOriginMC, sdfRayDirMC);
  // Start at the near plane or the box, whichever is farther: the camera may be inside.
  float sdfT = max(sdfBox.x, sdfNear / max(-sdfRayDirVC.z, 1e-6) * sdfMCPerVC);
  if (sdfT > sdfBox.y)
  {
    discard;
  }
  int sdfSteps = 0;
  bool sdfHit = false;
  float sdfEpsMC = 0.0;
  // A uniform bound keeps the compiler from unrolling the loop.
  for (int sdfI = 0; sdfI < sdfMaxSteps; ++sdfI)
  {
    float sdfD = sdfEval(sdfRayOriginMC + sdfT * sdfRayDirMC);
    // The tolerance follows the pixel footprint at this distance.
    sdfEpsMC = (sdfPixelConst + sdfT / sdfMCPerVC * sdfPixelSlope) * sdfMCPerVC;
    sdfSteps = sdfI + 1;
    if (sdfD < sdfEpsMC)
    {
      sdfHit = true;
      break;
    }
    sdfT += sdfD;
    if (sdfT > sdfBox.y)
    {
      break;
    }
  }
  if (!sdfHit)
  {
    discard;
  }
  // Refinement: a few more steps converge onto the surface from either side.
  for (int sdfR = 0; sdfR < 3; ++sdfR)
  {
    sdfT += sdfEval(sdfRayOriginMC + sdfT * sdfRayDirMC);
  }
  vec3 sdfHitMC = sdfRayOriginMC + sdfT * sdfRayDirMC;
  vertexVC = sdfMCVC * vec4(sdfHitMC, 1.0);
  vec4 sdfPosDC = sdfVCDC * vertexVC;
  gl_FragDepth = clamp(0.5 * (sdfPosDC.z / sdfPosDC.w) + 0.5, 0.0, 1.0);
