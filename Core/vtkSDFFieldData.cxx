#include "vtkSDFFieldData.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSDFGrid.h"
#include "vtkSDFNode.h"
#include "vtkSDFSceneIO.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSDFFieldData);

namespace
{
bool OwnSDF(vtkDataObject* data)
{
  auto* fd = data ? data->GetFieldData() : nullptr;
  auto* a = fd
    ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtkSDFFieldData::GetSDFArrayName()))
    : nullptr;
  return a && a->GetNumberOfValues() > 0;
}

// The JSON of a data object for which OwnSDF() holds.
const std::string& OwnText(vtkDataObject* data)
{
  return vtkStringArray::SafeDownCast(
    data->GetFieldData()->GetAbstractArray(vtkSDFFieldData::GetSDFArrayName()))
    ->GetValue(0);
}

bool ValidBox(const double b[6])
{
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(b[i]))
    {
      return false;
    }
  }
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

// Grid nodes carry their values as field arrays beside the JSON; each needs a name of
// its own (two level sets combined may both be called "SDFGrid0").
void CollectGrids(vtkSDFNode* node, std::vector<vtkSDFGrid*>& grids)
{
  if (auto* grid = vtkSDFGrid::SafeDownCast(node))
  {
    grids.push_back(grid);
  }
  for (int i = 0; i < node->GetNumberOfChildren(); ++i)
  {
    CollectGrids(node->GetChild(i), grids);
  }
}

bool WriteGridArrays(vtkSDFNode* node, vtkFieldData* fd, std::string& error)
{
  std::vector<vtkSDFGrid*> grids;
  CollectGrids(node, grids);
  std::vector<std::string> used;
  for (vtkSDFGrid* grid : grids)
  {
    std::string name = grid->GetFieldName() ? grid->GetFieldName() : "";
    for (int k = 0; name.empty() || std::find(used.begin(), used.end(), name) != used.end(); ++k)
    {
      name = "SDFGrid" + std::to_string(k);
    }
    grid->SetFieldName(name.c_str());
    used.push_back(name);
    if (!grid->WriteFieldArrays(fd))
    {
      error = "the grid node '" + name + "' has no valid image";
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
void vtkSDFFieldData::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Arrays: " << GetSDFArrayName() << ", " << GetTimeArrayName() << ", "
     << GetBoundsArrayName() << "\n";
}

//------------------------------------------------------------------------------
vtkDataObject* vtkSDFFieldData::FindSDFData(vtkDataObject* data)
{
  if (!data)
  {
    return nullptr;
  }
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(data))
  {
    // Leaves first: they hold the geometry (a piece's slab) the SDF comes with, while
    // ParaView may also copy the field data onto the composite itself.
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (OwnSDF(it->GetCurrentDataObject()))
      {
        return it->GetCurrentDataObject();
      }
    }
  }
  return OwnSDF(data) ? data : nullptr;
}

//------------------------------------------------------------------------------
std::string vtkSDFFieldData::GetSDFText(vtkDataObject* data)
{
  vtkDataObject* d = FindSDFData(data);
  if (!d)
  {
    return std::string();
  }
  return OwnText(d);
}

//------------------------------------------------------------------------------
bool vtkSDFFieldData::GetTime(vtkDataObject* data, double& time)
{
  vtkDataObject* d = FindSDFData(data);
  if (!d)
  {
    d = data;
  }
  if (!d)
  {
    return false;
  }
  auto* t = vtkDoubleArray::SafeDownCast(d->GetFieldData()->GetArray(GetTimeArrayName()));
  if (t && t->GetNumberOfValues() > 0)
  {
    time = t->GetValue(0);
    return true;
  }
  if (d->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    time = d->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
    return true;
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkSDFFieldData::GetRegion(vtkDataObject* data, double bounds[6])
{
  vtkDataObject* d = FindSDFData(data);
  if (!d)
  {
    return false;
  }
  auto* b = vtkDoubleArray::SafeDownCast(d->GetFieldData()->GetArray(GetBoundsArrayName()));
  if (!b || b->GetNumberOfValues() < 6)
  {
    return false;
  }
  for (int i = 0; i < 6; ++i)
  {
    bounds[i] = b->GetValue(i);
  }
  return ValidBox(bounds);
}

//------------------------------------------------------------------------------
void vtkSDFFieldData::PassSDF(vtkDataObject* input, vtkDataObject* output)
{
  vtkDataObject* from = FindSDFData(input);
  if (!from || !output || from == output)
  {
    return;
  }
  vtkFieldData* fd = from->GetFieldData();
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    output->GetFieldData()->AddArray(fd->GetAbstractArray(i));
  }
}

//------------------------------------------------------------------------------
bool vtkSDFFieldData::WriteSDF(vtkSDFNode* node, vtkFieldData* fd, std::string& error)
{
  if (!WriteGridArrays(node, fd, error))
  {
    return false;
  }
  vtkNew<vtkStringArray> text;
  text->SetName(GetSDFArrayName());
  text->InsertNextValue(vtkSDFSceneIO::WriteNode(node));
  fd->AddArray(text);
  return true;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFFieldData::ReadNode(vtkDataObject* data, double time, std::string& error)
{
  vtkDataObject* d = FindSDFData(data);
  if (!d)
  {
    error = std::string("the input carries no SDF (a string field array named \"") +
      GetSDFArrayName() + "\")";
    return nullptr;
  }
  std::string msg;
  vtkSDFNode* node = vtkSDFSceneIO::ReadNode(OwnText(d), msg, "", time, d->GetFieldData());
  if (!node)
  {
    error = "the input's SDF is not a valid node tree: " + msg;
    return nullptr;
  }
  node->SetTime(time);
  return node;
}

//------------------------------------------------------------------------------
void vtkSDFFieldData::MakeBox(const double b[6], vtkPolyData* output)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int i = 0; i < 8; ++i)
  {
    pts->InsertNextPoint(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]);
  }
  // Corner i has bit 0 = +x, bit 1 = +y, bit 2 = +z; each face is two triangles wound
  // counter-clockwise seen from outside, as vtkSDFMapper draws its own proxy.
  const vtkIdType tris[12][3] = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
  vtkNew<vtkCellArray> polys;
  for (const auto& t : tris)
  {
    polys->InsertNextCell(3, t);
  }
  output->SetPoints(pts);
  output->SetPolys(polys);
}

//------------------------------------------------------------------------------
bool vtkSDFFieldData::MakeProxy(vtkSDFNode* node, double time, const double region[6], int piece,
  int numberOfPieces, vtkPolyData* output, std::string& error)
{
  output->Initialize();
  if (!node)
  {
    error = "no SDF";
    return false;
  }
  std::string msg;
  if (!node->Validate(msg))
  {
    error = "invalid SDF: " + msg;
    return false;
  }
  node->SetTime(time);
  double b[6];
  if (!node->ComputeBounds(b))
  {
    if (!region || !ValidBox(region))
    {
      error = "the SDF is unbounded (e.g. a plane): give a region (ProxyBounds) to output";
      return false;
    }
    std::copy(region, region + 6, b);
  }
  else if (region && ValidBox(region))
  {
    // A region also limits a bounded SDF, as vtkSDFMapper's ProxyBounds do.
    for (int i = 0; i < 3; ++i)
    {
      b[2 * i] = std::max(b[2 * i], region[2 * i]);
      b[2 * i + 1] = std::min(b[2 * i + 1], region[2 * i + 1]);
    }
  }
  if (!ValidBox(b))
  {
    error = "the SDF's box is empty or not finite";
    return false;
  }

  // The arrays every piece carries: the tree, its grids, the time and the whole box.
  vtkNew<vtkFieldData> arrays;
  if (!WriteSDF(node, arrays, error))
  {
    return false;
  }
  vtkNew<vtkDoubleArray> t;
  t->SetName(GetTimeArrayName());
  t->InsertNextValue(time);
  arrays->AddArray(t);
  vtkNew<vtkDoubleArray> whole;
  whole->SetName(GetBoundsArrayName());
  for (int i = 0; i < 6; ++i)
  {
    whole->InsertNextValue(b[i]);
  }
  arrays->AddArray(whole);

  if (numberOfPieces > 1)
  {
    if (piece < 0 || piece >= numberOfPieces)
    {
      // A piece beyond the split is empty but still knows the SDF.
      output->GetFieldData()->PassData(arrays);
      return true;
    }
    int axis = 0;
    for (int i = 1; i < 3; ++i)
    {
      if (b[2 * i + 1] - b[2 * i] > b[2 * axis + 1] - b[2 * axis])
      {
        axis = i;
      }
    }
    const double lo = b[2 * axis];
    const double len = b[2 * axis + 1] - lo;
    b[2 * axis] = lo + len * piece / numberOfPieces;
    b[2 * axis + 1] =
      piece + 1 == numberOfPieces ? lo + len : lo + len * (piece + 1) / numberOfPieces;
  }
  MakeBox(b, output);
  output->GetFieldData()->PassData(arrays);
  return true;
}
