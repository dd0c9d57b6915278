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
  int sdfSteps = 0;
  float sdfEpsMC = 0.0;
  float sdfTOut = sdfT;
  float sdfFOut = 1.0;
  float sdfTIn = -1.0;
  float sdfFIn = 0.0;
  // A centre outside the box, on a fragment of it, lies at the box's silhouette (closest 0).
  float sdfClosest = 0.0;
  bool sdfHit = sdfT <= sdfBox.y &&
    sdfMarch(sdfRayOriginMC, sdfRayDirMC, sdfT, sdfBox.y, sdfMCPerVC, sdfTOut, sdfFOut, sdfTIn,
      sdfFIn, sdfSteps, sdfEpsMC, sdfClosest);
  //SDF::Coverage::Impl
  if (!sdfHit)
  {
    discard;
  }
  // Regula falsi (Illinois variant) on the bracket, to the zero crossing.
  if (sdfTIn >= 0.0)
  {
    int sdfSide = 0;
    for (int sdfR = 0; sdfR < 8 && sdfTIn - sdfTOut > 1e-4 * sdfEpsMC; ++sdfR)
    {
      float sdfTM = sdfTOut + (sdfTIn - sdfTOut) * sdfFOut / (sdfFOut - sdfFIn);
      float sdfFM = sdfEval(sdfRayOriginMC + sdfTM * sdfRayDirMC);
      if (sdfFM > 0.0)
      {
        sdfTOut = sdfTM;
        sdfFOut = sdfFM;
        sdfFIn *= sdfSide == 1 ? 0.5 : 1.0;
        sdfSide = 1;
      }
      else
      {
        sdfTIn = sdfTM;
        sdfFIn = sdfFM;
        sdfFOut *= sdfSide == -1 ? 0.5 : 1.0;
        sdfSide = -1;
      }
    }
    sdfT = sdfTOut + (sdfTIn - sdfTOut) * sdfFOut / (sdfFOut - sdfFIn);
  }
  // A ray that starts inside the solid (the near plane cuts it) hits where it starts.
  sdfT = max(sdfT, sdfTStart);
  vec3 sdfHitMC = sdfRayOriginMC + sdfT * sdfRayDirMC;
  vertexVC = sdfMCVC * vec4(sdfHitMC, 1.0);
  vec4 sdfPosDC = sdfVCDC * vertexVC;
  float sdfFragDepth = clamp(0.5 * (sdfPosDC.z / sdfPosDC.w) + 0.5, 0.0, 1.0);
  gl_FragDepth = sdfFragDepth;
