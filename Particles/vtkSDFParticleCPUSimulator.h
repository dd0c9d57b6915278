/**
 * @class   vtkSDFParticleCPUSimulator
 * @brief   CPU reference of the ball simulation: the shared step
 *          (Shaders/particles/sdfParticleStep.glsl) compiled as C++ against the node's
 *          Evaluate(), one ball per iteration of a vtkSMPTools loop.
 *
 * Private to SDFTrace::Particles (vtkSDFParticleFilter with UseGPU off). Input: a State
 * and, per step, the SDF (Update()d at the step's time) and the Settings. Output: the
 * advanced State, with the ball-ball collisions of vtkSDFParticleCollisions after the step
 * when the Settings ask for them. Debian's VTK defaults to the Sequential SMP backend; the loop
 * runs on STDThread unless VTK_SMP_BACKEND_IN_USE or the caller chose a backend.
 */
#ifndef vtkSDFParticleCPUSimulator_h
#define vtkSDFParticleCPUSimulator_h

#include "vtkSDFParticleCollisions.h" // the ball-ball pass
#include "vtkSDFParticleSimulator.h"

class vtkSDFParticleCPUSimulator : public vtkSDFParticleSimulator
{
public:
  static vtkSDFParticleCPUSimulator* New();
  vtkTypeMacro(vtkSDFParticleCPUSimulator, vtkSDFParticleSimulator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool SetState(const sdftrace::particles::State& state) override;
  bool GetState(sdftrace::particles::State& state) override;
  bool Step(vtkSDFNode* sdf, const sdftrace::particles::Settings& settings) override;

  /** The SMP backend the steps run on. */
  static const char* GetEffectiveBackend();

protected:
  vtkSDFParticleCPUSimulator();
  ~vtkSDFParticleCPUSimulator() override;

  sdftrace::particles::State Balls;
  vtkSDFParticleCollisions Collisions;

private:
  vtkSDFParticleCPUSimulator(const vtkSDFParticleCPUSimulator&) = delete;
  void operator=(const vtkSDFParticleCPUSimulator&) = delete;
};

#endif
