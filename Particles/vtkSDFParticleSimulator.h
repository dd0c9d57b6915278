/**
 * @class   vtkSDFParticleSimulator
 * @brief   Interface of the engines that advance balls against an SDF: the GPU ping-pong
 *          (vtkSDFParticleGPUSimulator) and the CPU reference (vtkSDFParticleCPUSimulator).
 *
 * Private to SDFTrace::Particles; vtkSDFParticleFilter owns one of each as needed. Input:
 * a State (SetState), then Step() calls with the SDF at the step's time (already
 * Update()d) and the step's Settings. Output: GetState() copies the current balls back.
 */
#ifndef vtkSDFParticleSimulator_h
#define vtkSDFParticleSimulator_h

#include "vtkObject.h"
#include "vtkSDFParticleState.h" // State, Settings

#include <initializer_list> // std::initializer_list
#include <sstream>          // std::ostringstream
#include <string>           // std::string

class vtkSDFNode;

class vtkSDFParticleSimulator : public vtkObject
{
public:
  vtkTypeMacro(vtkSDFParticleSimulator, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Replaces the balls; false (with an error) when they cannot be held. */
  virtual bool SetState(const sdftrace::particles::State& state) = 0;

  /** Copies the current balls into state. */
  virtual bool GetState(sdftrace::particles::State& state) = 0;

  /** Advances every ball by one time step (Settings::SubSteps sub-steps). */
  virtual bool Step(vtkSDFNode* sdf, const sdftrace::particles::Settings& settings) = 0;

  /** Number of balls held. */
  vtkGetMacro(NumberOfBalls, vtkIdType);

  /**
   * Why the last call failed. The simulators do not print: the filter reports the
   * message as its own error, where the user observes it.
   */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSDFParticleSimulator() = default;
  ~vtkSDFParticleSimulator() override = default;

  /** Records the streamed arguments as the last error and returns false. */
  template <typename... Args>
  bool Fail(const Args&... args)
  {
    std::ostringstream msg;
    (void)std::initializer_list<int>{ ((void)(msg << args), 0)... };
    this->LastError = msg.str();
    return false;
  }

  vtkIdType NumberOfBalls = 0;
  std::string LastError;

private:
  vtkSDFParticleSimulator(const vtkSDFParticleSimulator&) = delete;
  void operator=(const vtkSDFParticleSimulator&) = delete;
};

#endif
