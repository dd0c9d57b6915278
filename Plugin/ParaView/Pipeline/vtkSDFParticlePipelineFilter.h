/**
 * @class   vtkSDFParticlePipelineFilter
 * @brief   vtkSDFParticleFilter with its inputs in ParaView's order: the SDF on port 0,
 *          the optional seed points on port 1.
 *
 * ParaView (the GUI and paraview.simple) connects the selected source to a filter's
 * port 0; for vtkSDFParticleFilter that is the seed port, so the SDF's box would become
 * eight seed balls. This subclass only swaps the two ports (their information and the
 * input vectors of every request); the simulation, its properties, time steps and
 * piece handling (rank 0 simulates every ball) are vtkSDFParticleFilter's.
 *
 * Input: port 0, data carrying an SDF (vtkSDFFieldData); port 1 (optional), a
 * vtkPointSet of seeds. Output: as vtkSDFParticleFilter.
 * ParaView: "SDF Particles" (Plugin/ParaView/SDFTrace/SDFParticles.xml).
 */
#ifndef vtkSDFParticlePipelineFilter_h
#define vtkSDFParticlePipelineFilter_h

#include "SDFTraceParaViewPipelineModule.h" // export macro
#include "vtkSDFParticleFilter.h"

class SDFTRACEPARAVIEWPIPELINE_EXPORT vtkSDFParticlePipelineFilter : public vtkSDFParticleFilter
{
public:
  static vtkSDFParticlePipelineFilter* New();
  vtkTypeMacro(vtkSDFParticlePipelineFilter, vtkSDFParticleFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Hands the request to vtkSDFParticleFilter with the two input ports swapped. */
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkSDFParticlePipelineFilter() = default;
  ~vtkSDFParticlePipelineFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkSDFParticlePipelineFilter(const vtkSDFParticlePipelineFilter&) = delete;
  void operator=(const vtkSDFParticlePipelineFilter&) = delete;
};

#endif
