#include "vtkSDFSceneIO.h"

#include "vtkObjectFactory.h"
#include "vtkSDFJSON.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeReader.h"
#include "vtkSDFNodeWriter.h"

vtkStandardNewMacro(vtkSDFSceneIO);

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(const std::string& json, std::string& error)
{
  return vtkSDFSceneIO::ReadNode(json, error, std::string(), 0.0);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(
  const std::string& json, std::string& error, const std::string& path, double time)
{
  return vtkSDFSceneIO::ReadNode(json, error, path, time, nullptr);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFSceneIO::ReadNode(const std::string& json, std::string& error,
  const std::string& path, double time, vtkFieldData* arrays)
{
  // The reader never copies or prints the parsed value whole, and stops at the depth of
  // the deepest tree (GetMaximumDepth()): any nesting of the text is safe here.
  sdftrace::json::Json j;
  if (!sdftrace::json::Parse(json, j, error, -1))
  {
    error = sdftrace::ValidUTF8(error);
    return nullptr;
  }
  vtkSmartPointer<vtkSDFNode> node = sdftrace::ReadNodeTree(j, path, time, arrays, error);
  if (!node)
  {
    error = sdftrace::ValidUTF8(error);
    return nullptr;
  }
  node->Register(nullptr);
  return node;
}

//------------------------------------------------------------------------------
std::string vtkSDFSceneIO::WriteNode(vtkSDFNode* node)
{
  return node ? sdftrace::json::PrettyPrint(sdftrace::NodeJson(node)) : std::string("null\n");
}

//------------------------------------------------------------------------------
std::string vtkSDFSceneIO::FormatJSON(const std::string& json)
{
  sdftrace::json::Json j;
  std::string error;
  // Not JSON, or nested too deep to print: leave the text alone.
  return sdftrace::json::Parse(json, j, error) ? sdftrace::json::PrettyPrint(j) : json;
}

//------------------------------------------------------------------------------
void vtkSDFSceneIO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumDepth: " << vtkSDFSceneIO::GetMaximumDepth() << "\n";
}
