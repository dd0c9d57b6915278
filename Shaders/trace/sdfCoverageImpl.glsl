  // sdfCoverageImpl.glsl -- SDFTrace multisample coverage of one fragment.
  //
  // Fills: the Coverage Impl tag of sdfTraceImpl.glsl, after the pixel centre's ray. Inputs:
  // that ray's trace (sdfHit, its bracket, sdfClosest), sdfSampleCount and
  // sdfSampleOffsets (the framebuffer's sample positions), sdfDCVC and sdfViewport.
  // Outputs: gl_SampleMask, set from the sample rays that hit, as the rasterizer's coverage
  // does for a mesh; where the centre misses and a sample hits, the ray and its trace are
  // that sample's, so the fragment is shaded and its depth written there. A pixel is traced
  // per sample only near a silhouette: the centre's ray passed within a footprint of the
  // surface, or the surface ends within the pixel (a corner of the pixel, taken onto the
  // tangent plane at the centre's hit, lies outside it).
#ifdef SDF_SAMPLE_MASK
  // Once written anywhere, the mask must be written on every path: all samples by default.
  gl_SampleMask[0] = -1;
  if (sdfSampleCount > 1)
  {
    bool sdfEdge = !sdfHit && sdfClosest * sdfPixelTolerance < 1.0;
    if (sdfHit)
    {
      float sdfTC = sdfTIn >= 0.0 ? sdfTOut + (sdfTIn - sdfTOut) * sdfFOut / (sdfFOut - sdfFIn)
                                  : sdfT;
      vec3 sdfPC = sdfRayOriginMC + max(sdfTC, sdfTStart) * sdfRayDirMC;
      vec3 sdfNC = sdfNormalMC(sdfPC, max(sdfEpsMC, 1e-6 * sdfSceneScale));
      float sdfFoot = sdfEpsMC / sdfPixelTolerance;
      for (int sdfK = 0; sdfK < 4 && !sdfEdge; ++sdfK)
      {
        vec3 sdfO;
        vec3 sdfDir;
        float sdfPerVC;
        sdfSampleRay(vec2(sdfK < 2 ? -0.5 : 0.5, (sdfK & 1) == 0 ? -0.5 : 0.5), cameraParallel != 0,
          sdfO, sdfDir, sdfPerVC);
        float sdfDen = dot(sdfDir, sdfNC);
        float sdfTP = abs(sdfDen) > 1e-3 ? dot(sdfPC - sdfO, sdfNC) / sdfDen : -1.0;
        sdfEdge = sdfTP < 0.0 || sdfEval(sdfO + sdfTP * sdfDir) > 0.1 * sdfFoot;
      }
    }
    if (sdfEdge)
    {
      int sdfMask = 0;
      bool sdfAdopted = sdfHit;
      for (int sdfS = 0; sdfS < sdfSampleCount; ++sdfS)
      {
        vec3 sdfO;
        vec3 sdfDir;
        float sdfPerVC;
        vec3 sdfDirVC = sdfSampleRay(sdfSampleOffsets[sdfS], cameraParallel != 0, sdfO, sdfDir, sdfPerVC);
        vec2 sdfB = sdfBoxInterval(sdfO, sdfDir);
        float sdfTS = max(sdfB.x, sdfNear / max(-sdfDirVC.z, 1e-6) * sdfPerVC);
        float sdfTSStart = sdfTS;
        sdfB.y = min(sdfB.y, sdfFar / max(-sdfDirVC.z, 1e-6) * sdfPerVC);
        float sdfTO, sdfFO, sdfTI, sdfFI, sdfEpsS, sdfCloseS;
        int sdfStepsS;
        if (sdfTS <= sdfB.y &&
          sdfMarch(sdfO, sdfDir, sdfTS, sdfB.y, sdfPerVC, sdfTO, sdfFO, sdfTI, sdfFI, sdfStepsS,
            sdfEpsS, sdfCloseS))
        {
          sdfMask |= 1 << sdfS;
          if (!sdfAdopted)
          {
            // The first sample that hits stands for the fragment.
            sdfAdopted = true;
            sdfRayOriginMC = sdfO;
            sdfRayDirMC = sdfDir;
            sdfRayDirVC = sdfDirVC;
            sdfMCPerVC = sdfPerVC;
            sdfBox = sdfB;
            sdfT = sdfTS;
            sdfTStart = sdfTSStart;
            sdfTOut = sdfTO;
            sdfFOut = sdfFO;
            sdfTIn = sdfTI;
            sdfFIn = sdfFI;
            sdfSteps = sdfStepsS;
            sdfEpsMC = sdfEpsS;
          }
        }
      }
      if (sdfMask == 0)
      {
        discard;
      }
      sdfHit = true;
      gl_SampleMask[0] = sdfMask;
    }
  }
#endif
