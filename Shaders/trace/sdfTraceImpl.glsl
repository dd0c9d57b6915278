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
  // Start at the near plane or the box, whichever is farther: the camera may be inside;
  // stop at the far plane or the box, whichever is nearer.
  float sdfT = max(sdfBox.x, sdfNear / max(-sdfRayDirVC.z, 1e-6) * sdfMCPerVC);
  float sdfTStart = sdfT;
  sdfBox.y = min(sdfBox.y, sdfFar / max(-sdfRayDirVC.z, 1e-6) * sdfMCPerVC);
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
  // Refinement toward the zero crossing. Where the value falls along the ray, the secant
  // over one tolerance predicts the crossing: exactly for a flat face, however grazing
  // the ray, where plain sphere steps would crawl by d * sin(angle). The prediction is
  // kept only if it at least halves the value; a ray that brushes a silhouette (no
  // crossing near) takes the plain sphere step instead.
  float sdfA = sdfEval(sdfRayOriginMC + sdfT * sdfRayDirMC);
  for (int sdfR = 0; sdfR < 3; ++sdfR)
  {
    float sdfFall = (sdfA - sdfEval(sdfRayOriginMC + (sdfT + sdfEpsMC) * sdfRayDirMC)) / sdfEpsMC;
    float sdfTC = sdfT + (sdfFall > 1.0 / 64.0 ? sdfA / sdfFall : sdfA);
    float sdfC = sdfEval(sdfRayOriginMC + sdfTC * sdfRayDirMC);
    if (sdfFall > 1.0 / 64.0 && !(abs(sdfC) < 0.5 * abs(sdfA)))
    {
      sdfTC = sdfT + sdfA;
      sdfC = sdfEval(sdfRayOriginMC + sdfTC * sdfRayDirMC);
    }
    sdfT = sdfTC;
    sdfA = sdfC;
  }
  // A ray that starts inside the solid (the near plane cuts it) hits where it starts.
  sdfT = max(sdfT, sdfTStart);
  vec3 sdfHitMC = sdfRayOriginMC + sdfT * sdfRayDirMC;
  vertexVC = sdfMCVC * vec4(sdfHitMC, 1.0);
  vec4 sdfPosDC = sdfVCDC * vertexVC;
  float sdfFragDepth = clamp(0.5 * (sdfPosDC.z / sdfPosDC.w) + 0.5, 0.0, 1.0);
  gl_FragDepth = sdfFragDepth;
