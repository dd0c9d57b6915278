#include "vtkSDFSurfaceRepresentation.h"

#include "vtkObjectFactory.h"
#include "vtkSDFSurfaceMapper.h"

vtkStandardNewMacro(vtkSDFSurfaceRepresentation);

//------------------------------------------------------------------------------
vtkSDFSurfaceRepresentation::vtkSDFSurfaceRepresentation()
{
  // Swap the superclass's mappers for ours, then let it wire the actor to them again.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkSDFSurfaceMapper::New();
  this->LODMapper = vtkSDFSurfaceMapper::New();
  this->SetupDefaults();
  this->SuppressLOD = true;
}

//------------------------------------------------------------------------------
vtkSDFSurfaceRepresentation::~vtkSDFSurfaceRepresentation() = default;

//------------------------------------------------------------------------------
vtkSDFSurfaceMapper* vtkSDFSurfaceRepresentation::GetSDFMapper()
{
  return static_cast<vtkSDFSurfaceMapper*>(this->Mapper);
}

namespace
{
// Both mappers get every setting: the LOD mapper is unused while LOD is suppressed, but
// keeping it in step costs nothing and keeps a later LOD mode honest.
template <class F>
void ForBoth(vtkMapper* a, vtkMapper* b, F f)
{
  f(static_cast<vtkSDFSurfaceMapper*>(a));
  f(static_cast<vtkSDFSurfaceMapper*>(b));
}
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetArrayIdNames(const char* pointArray, const char* cellArray)
{
  ForBoth(this->Mapper, this->LODMapper,
    [&](vtkSDFSurfaceMapper* m)
    {
      m->SetPointIdArrayName(pointArray ? pointArray : "vtkOriginalPointIds");
      m->SetCellIdArrayName(cellArray ? cellArray : "vtkOriginalCellIds");
    });
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFColoring(int mode)
{
  ForBoth(this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetColoringMode(mode); });
  this->Modified();
}

int vtkSDFSurfaceRepresentation::GetSDFColoring()
{
  return this->GetSDFMapper()->GetColoringMode();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFMaximumSteps(int steps)
{
  ForBoth(
    this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetMaximumSteps(steps); });
  this->Modified();
}

int vtkSDFSurfaceRepresentation::GetSDFMaximumSteps()
{
  return this->GetSDFMapper()->GetMaximumSteps();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFPixelTolerance(double tolerance)
{
  ForBoth(this->Mapper, this->LODMapper,
    [&](vtkSDFSurfaceMapper* m) { m->SetPixelTolerance(tolerance); });
  this->Modified();
}

double vtkSDFSurfaceRepresentation::GetSDFPixelTolerance()
{
  return this->GetSDFMapper()->GetPixelTolerance();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFShadows(bool on)
{
  ForBoth(this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetShadows(on); });
  this->Modified();
}

bool vtkSDFSurfaceRepresentation::GetSDFShadows()
{
  return this->GetSDFMapper()->GetShadows();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFInlineConstants(bool on)
{
  ForBoth(
    this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetInlineConstants(on); });
  this->Modified();
}

bool vtkSDFSurfaceRepresentation::GetSDFInlineConstants()
{
  return this->GetSDFMapper()->GetInlineConstants();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFShadowSoftness(double k)
{
  ForBoth(this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetShadowSoftness(k); });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFAmbientOcclusion(bool on)
{
  ForBoth(
    this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetAmbientOcclusion(on); });
  this->Modified();
}

bool vtkSDFSurfaceRepresentation::GetSDFAmbientOcclusion()
{
  return this->GetSDFMapper()->GetAmbientOcclusion();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFAmbientOcclusionScale(double scale)
{
  ForBoth(this->Mapper, this->LODMapper,
    [&](vtkSDFSurfaceMapper* m) { m->SetAmbientOcclusionScale(scale); });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::SetSDFColorRange(double lo, double hi)
{
  ForBoth(this->Mapper, this->LODMapper, [&](vtkSDFSurfaceMapper* m) { m->SetColorRange(lo, hi); });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDFMapper:\n";
  this->GetSDFMapper()->PrintSelf(os, indent.GetNextIndent());
}
