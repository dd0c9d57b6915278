#include "vtkSDFSurfaceMapper.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"

vtkStandardNewMacro(vtkSDFSurfaceMapper);

//------------------------------------------------------------------------------
vtkSDFSurfaceMapper::vtkSDFSurfaceMapper()
{
  this->Carrier = vtkPolyData::New();
  this->Superclass::SetInputDataObject(0, this->Carrier);
}

//------------------------------------------------------------------------------
vtkSDFSurfaceMapper::~vtkSDFSurfaceMapper()
{
  this->Carrier->Delete();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceMapper::SetInputDataObject(int port, vtkDataObject* data)
{
  (void)port;
  // The input connection never changes: a new connection modifies the mapper, and a
  // modified mapper rebuilds its shader (vtkOpenGLPolyDataMapper), which would happen on
  // every animation frame since ParaView delivers new data objects. The SDF block is
  // copied into Carrier instead; only a new tree structure rebuilds the shader.
  vtkDataObject* block = vtkSDFFieldData::FindSDFData(data);
  if (!block)
  {
    this->HasSDFInput = false;
    this->Block = nullptr;
    return;
  }
  if (block != this->Block || block->GetMTime() > this->CopyTime)
  {
    this->Block = block;
    if (auto* pd = vtkPolyData::SafeDownCast(block))
    {
      this->Carrier->ShallowCopy(pd);
    }
    else
    {
      // Not polydata (an image, a composite holding the field itself): a box of its
      // bounds carries its field data.
      double b[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
      if (auto* ds = vtkDataSet::SafeDownCast(block))
      {
        ds->GetBounds(b);
      }
      else if (auto* cd = vtkCompositeDataSet::SafeDownCast(block))
      {
        cd->GetBounds(b);
      }
      this->Carrier->Initialize();
      if (b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5])
      {
        vtkSDFFieldData::MakeBox(b, this->Carrier);
      }
      this->Carrier->GetFieldData()->ShallowCopy(block->GetFieldData());
    }
    this->CopyTime.Modified();
  }
  this->HasSDFInput = this->Carrier->GetNumberOfPoints() > 0;

  // Our boxes carry the whole region; when the block is only part of it (this rank's
  // slab under MPI) trace that part only. ProxyBounds is written without Modified():
  // vtkSDFMapper reads it at every render, and it must not rebuild the shader.
  double region[6];
  double b[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  if (this->HasSDFInput && vtkSDFFieldData::GetRegion(this->Carrier, region))
  {
    this->Carrier->GetBounds(b);
    bool whole = true;
    for (int i = 0; i < 6; ++i)
    {
      whole = whole && b[i] == region[i];
    }
    if (whole)
    {
      b[0] = 0.0;
      b[1] = -1.0;
    }
  }
  std::copy(b, b + 6, this->ProxyBounds);
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  if (this->HasSDFInput)
  {
    this->Superclass::RenderPiece(ren, act);
  }
}

//------------------------------------------------------------------------------
double* vtkSDFSurfaceMapper::GetBounds()
{
  if (!this->HasSDFInput)
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  return this->Superclass::GetBounds();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HasSDFInput: " << this->HasSDFInput << "\n";
}
