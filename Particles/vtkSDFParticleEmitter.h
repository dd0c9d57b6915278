/**
 * @class   vtkSDFParticleEmitter
 * @brief   The initial balls of vtkSDFParticleFilter: its seed points, or balls placed
 *          by the built-in emitter in a box or a ball.
 *
 * Private to SDFTrace::Particles. Input: the seeds (a vtkPointSet with optional point
 * arrays "Velocity", 3 components, and "Radius", 1 component; null or without points to
 * emit) and the SDF the balls collide with. Output: a State of NumberOfParticles emitted
 * balls or one ball per seed, checked (finite positions and velocities, positive radii,
 * values within the float range, memory available).
 *
 * Emitted balls: positions uniform in Bounds (BOX) or in the ball Center, Radius
 * (SPHERE), radii uniform in RadiusRange, velocity InitialVelocity, all from counter-based
 * random numbers of RandomSeed (so the same on any number of threads); each ball is put
 * where it does not overlap the SDF when one of a few tries finds such a place, and the
 * balls are numbered along a Z-order curve through the emitter. Seeds keep their order;
 * missing velocities are InitialVelocity, missing radii drawn from RadiusRange.
 */
#ifndef vtkSDFParticleEmitter_h
#define vtkSDFParticleEmitter_h

#include "vtkSDFParticleState.h" // State
#include "vtkType.h"             // vtkIdType

#include <string> // std::string

class vtkDataArray;
class vtkPointSet;
class vtkSDFNode;

class vtkSDFParticleEmitter
{
public:
  /** Emitter shapes (as vtkSDFParticleFilter's EmitterShapes). */
  enum Shapes
  {
    BOX = 0,
    SPHERE = 1
  };

  // The settings of vtkSDFParticleFilter's emitter properties (the filter sets them all).
  vtkIdType NumberOfParticles = 0;
  int Shape = BOX;
  double Bounds[6] = {};
  double Center[3] = {};
  double Radius = 0.0;
  double RadiusRange[2] = {};
  int RandomSeed = 0;
  double InitialVelocity[3] = {};

  /**
   * Fills state with the balls of seeds, or with emitted balls when seeds is null or has
   * no points. Returns false with error naming the problem on bad input.
   */
  bool Build(vtkPointSet* seeds, vtkSDFNode* sdf, sdftrace::particles::State& state,
    std::string& error) const;

private:
  bool CheckSettings(vtkPointSet* seeds, vtkIdType n, std::string& error) const;
  bool ReadSeedArrays(
    vtkPointSet* seeds, vtkDataArray*& vel, vtkDataArray*& rad, std::string& error) const;
  void PlaceEmitted(vtkIdType i, vtkSDFNode* sdf, double invL, double r, double p[3]) const;
  bool FillSeeds(vtkPointSet* seeds, vtkDataArray* vel, vtkDataArray* rad,
    sdftrace::particles::State& state, std::string& error) const;
  void FillEmitted(vtkSDFNode* sdf, sdftrace::particles::State& state) const;
  double RandomRadius(vtkIdType i) const;
};

#endif
