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
  // A hit is where the value changes sign along the ray: sdfTOut (value sdfFOut > 0)
  // and sdfTIn (value sdfFIn <= 0) bracket the crossing once sdfTIn >= 0. A ray that
  // only passes within the tolerance of the surface (a silhouette it does not cross)
  // goes on, so silhouettes lie where the surface is, not half a pixel outside it.
  float sdfTOut = sdfT;
  float sdfFOut = 1.0;
  float sdfTIn = -1.0;
  float sdfFIn = 0.0;
  // Over-relaxed steps (enhanced sphere tracing, Keinert et al. 2014): far from the
  // surface a step of sdfOmega times the value, kept only if the spheres at its two ends
  // still overlap; otherwise it is undone and plain steps follow.
  float sdfOmega = 1.3;
  // A uniform bound keeps the compiler from unrolling the loop.
  for (int sdfI = 0; sdfI < sdfMaxSteps; ++sdfI)
  {
    float sdfD = sdfEval(sdfRayOriginMC + sdfT * sdfRayDirMC);
    // The tolerance follows the pixel footprint at this distance.
    sdfEpsMC = sdfEpsAt(sdfT, sdfMCPerVC);
    sdfSteps = sdfI + 1;
    if (sdfOmega > 1.0 && abs(sdfD) + sdfFOut < sdfT - sdfTOut)
    {
      sdfOmega = 1.0;
      sdfT = sdfTOut + sdfFOut;
      continue;
    }
    if (sdfD <= 0.0)
    {
      // Inside at the first point: the near plane or the box cuts the solid.
      sdfTIn = sdfI == 0 ? -1.0 : sdfT;
      sdfFIn = sdfD;
      sdfHit = true;
      break;
    }
    // A surface that touches the ray without a sign change (a zero-thickness shell).
    if (sdfD < 1e-3 * sdfEpsMC)
    {
      sdfHit = true;
      break;
    }
    sdfTOut = sdfT;
    sdfFOut = sdfD;
    float sdfNext = sdfT + sdfOmega * sdfD;
    if (sdfD < sdfEpsMC)
    {
      sdfOmega = 1.0;
      // Near the surface: probe one tolerance ahead, and where the value falls, at the
      // secant's crossing when that lies within two more tolerances (a grazing ray along
      // a face). A sign change within those few tolerances is the hit; a ray brushing a
      // silhouette finds none and goes on by a sphere step from the last point probed,
      // or from the secant point when the two spheres certify the gap between.
      float sdfTB = sdfT + sdfEpsMC;
      float sdfB = sdfEval(sdfRayOriginMC + sdfTB * sdfRayDirMC);
      if (sdfB <= 0.0)
      {
        sdfTIn = sdfTB;
        sdfFIn = sdfB;
        sdfHit = true;
        break;
      }
      if (sdfD + sdfB < sdfEpsMC)
      {
        // The two spheres leave a gap, where a chord shorter than the tolerance may lie
        // (a ray clipping an edge): look at its middle and, where still open, quarters.
        float sdfH = 0.25 * sdfEpsMC;
        float sdfFM = sdfEval(sdfRayOriginMC + (sdfT + 2.0 * sdfH) * sdfRayDirMC);
        bool sdfLeft = sdfD + sdfFM < 2.0 * sdfH;
        float sdfF1 = sdfLeft ? sdfEval(sdfRayOriginMC + (sdfT + sdfH) * sdfRayDirMC) : 1.0;
        float sdfF3 = sdfF1 > 0.0 && sdfFM > 0.0 && sdfFM + sdfB < 2.0 * sdfH
          ? sdfEval(sdfRayOriginMC + (sdfT + 3.0 * sdfH) * sdfRayDirMC)
          : 1.0;
        if (sdfF1 <= 0.0 || sdfFM <= 0.0 || sdfF3 <= 0.0)
        {
          float sdfK = sdfF1 <= 0.0 ? 1.0 : (sdfFM <= 0.0 ? 2.0 : 3.0);
          sdfTIn = sdfT + sdfK * sdfH;
          sdfFIn = sdfK == 1.0 ? sdfF1 : (sdfK == 2.0 ? sdfFM : sdfF3);
          sdfTOut = sdfK == 3.0 ? sdfT + 2.0 * sdfH : (sdfK == 2.0 && sdfLeft ? sdfT + sdfH : sdfT);
          sdfFOut = sdfK == 3.0 ? sdfFM : (sdfK == 2.0 && sdfLeft ? sdfF1 : sdfD);
          sdfHit = true;
          break;
        }
      }
      sdfNext = sdfTB + sdfB;
      float sdfFall = (sdfD - sdfB) / sdfEpsMC;
      float sdfTC = sdfT + sdfD / max(sdfFall, 1e-30);
      if (sdfFall > 0.0 && sdfTC <= sdfTB + 2.0 * sdfEpsMC)
      {
        float sdfC = sdfEval(sdfRayOriginMC + sdfTC * sdfRayDirMC);
        if (sdfC <= 0.0)
        {
          sdfTOut = sdfTB;
          sdfFOut = sdfB;
          sdfTIn = sdfTC;
          sdfFIn = sdfC;
          sdfHit = true;
          break;
        }
        if (sdfB + sdfC >= sdfTC - sdfTB)
        {
          sdfNext = max(sdfNext, sdfTC + sdfC);
        }
      }
    }
    // A relaxed step past the exit is not checked: take the plain one there.
    sdfT = sdfNext > sdfBox.y ? sdfT + sdfD : sdfNext;
    if (sdfT > sdfBox.y)
    {
      break;
    }
  }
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
