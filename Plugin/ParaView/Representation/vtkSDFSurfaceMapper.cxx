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
  this->Placeholder = vtkPolyData::New();
  this->Carrier = vtkPolyData::New();
}

//------------------------------------------------------------------------------
vtkSDFSurfaceMapper::~vtkSDFSurfaceMapper()
{
  this->Placeholder->Delete();
  this->Carrier->Delete();
}

//------------------------------------------------------------------------------
void vtkSDFSurfaceMapper::SetInputDataObject(int port, vtkDataObject* data)
{
  vtkDataObject* block = vtkSDFFieldData::FindSDFData(data);
  auto* pd = vtkPolyData::SafeDownCast(block);
  if (block && !pd)
  {
    // A block that is not polydata (an image, a composite holding the field itself): a
    // box of its bounds carries its field data, rebuilt only when the block changes so
    // the shader is kept.
    if (this->Carrier->GetMTime() < block->GetMTime())
    {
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
    pd = this->Carrier;
  }
  this->HasSDFInput = pd && pd->GetNumberOfPoints() > 0;
  double region[6];
  if (this->HasSDFInput && vtkSDFFieldData::GetRegion(pd, region))
  {
    // Our boxes: trace this piece's slab only (see the class description).
    double b[6];
    pd->GetBounds(b);
    this->SetProxyBounds(b);
  }
  else
  {
    this->SetProxyBounds(0.0, -1.0, 0.0, -1.0, 0.0, -1.0);
  }
  this->Superclass::SetInputDataObject(port, this->HasSDFInput ? pd : this->Placeholder);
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
