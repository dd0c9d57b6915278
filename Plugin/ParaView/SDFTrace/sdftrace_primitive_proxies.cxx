// sdftrace_primitive_proxies -- writes the ParaView source proxies of the primitives.
//
//   sdftrace_primitive_proxies OUTPUT.xml
//
// Run at build time: every primitive the node factory knows (vtkSDFPrimitive) becomes a
// source proxy "SDF <Type>" of vtkSDFPrimitiveSource whose properties are the
// primitive's declared parameters (name, components, defaults, constraint), set through
// vtkSDFPrimitiveSource::SetParameter(name, ...). A new primitive therefore appears in
// ParaView without any XML of its own. The file is written to a temporary name and
// renamed, so a failed run leaves no partial XML.
#include "vtkNew.h"
#include "vtkSDFAtomicFile.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFPrimitive.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <string>

namespace
{
// "majorRadius" -> "MajorRadius" (the property name) or "Major Radius" (the label).
std::string Words(const std::string& name, bool spaced)
{
  std::string out;
  for (size_t i = 0; i < name.size(); ++i)
  {
    const char c = name[i];
    if (i == 0)
    {
      out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      continue;
    }
    if (spaced && std::isupper(static_cast<unsigned char>(c)))
    {
      out += ' ';
    }
    out += c;
  }
  return out;
}

std::string Escape(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void WriteParameter(std::ostream& os, vtkSDFPrimitive* node, int i)
{
  const std::string name = node->GetParameterName(i);
  const int size = node->GetParameterSize(i);
  os << "      <DoubleVectorProperty name=\"" << Words(name, false) << "\" label=\""
     << Words(name, true) << "\"\n        command=\"SetParameter\" initial_string=\"" << name
     << "\" number_of_elements=\"" << size << "\" default_values=\"";
  for (int c = 0; c < size; ++c)
  {
    os << (c ? " " : "") << node->GetParameter(name.c_str(), c);
  }
  os << "\">\n";
  const int constraint = node->GetParameterConstraint(i);
  if (constraint == vtkSDFNode::POSITIVE || constraint == vtkSDFNode::NON_NEGATIVE)
  {
    os << "        <DoubleRangeDomain name=\"range\" min=\"0\"/>\n";
  }
  else if (constraint == vtkSDFNode::UNIT_INTERVAL)
  {
    os << "        <DoubleRangeDomain name=\"range\" min=\"0\" max=\"1\"/>\n";
  }
  os << "        <Documentation>The \"" << name << "\" parameter of the " << node->GetNodeType()
     << " node: " << Escape(vtkSDFNode::GetConstraintDescription(constraint))
     << ".</Documentation>\n      </DoubleVectorProperty>\n";
}

void WriteProxy(std::ostream& os, vtkSDFPrimitive* node)
{
  const std::string type = node->GetNodeType();
  double b[6];
  const bool bounded = node->ComputeBounds(b);
  const std::string help =
    Escape(node->GetDescription()) + (bounded ? "" : " Unbounded: ProxyBounds is the box shown.");
  os << "    <SourceProxy name=\"SDF" << Words(type, false) << "\" class=\"vtkSDFPrimitiveSource\""
     << " label=\"SDF " << Words(type, true) << "\"\n      base_proxygroup=\"sdftrace_bases\""
     << " base_proxyname=\"SDFPrimitiveBase\">\n"
     << "      <Documentation short_help=\"" << help << "\">\n        " << help
     << " The output is the primitive's box carrying its SDF as field data; show it with\n"
     << "        the \"SDF Surface\" representation, or combine and transform it with the SDF"
     << " filters.\n      </Documentation>\n"
     << "      <StringVectorProperty name=\"NodeType\" command=\"SetNodeType\" "
        "number_of_elements=\"1\"\n        default_values=\""
     << type << "\" panel_visibility=\"never\">\n"
     << "        <Documentation>The JSON type of the primitive.</Documentation>\n"
     << "      </StringVectorProperty>\n";
  for (int i = 0; i < node->GetNumberOfParameters(); ++i)
  {
    WriteParameter(os, node, i);
  }
  os << "      <DoubleVectorProperty name=\"ProxyBounds\" command=\"SetProxyBounds\" "
        "number_of_elements=\"6\"\n        default_values=\""
     << (bounded ? "0 -1 0 -1 0 -1" : "-5 5 -5 5 -5 5") << "\" panel_visibility=\"advanced\">\n"
     << "        <Documentation>Box output for an unbounded primitive, and a limit of a bounded"
        " one\n        (empty, the default for bounded primitives: no limit).</Documentation>\n"
     << "      </DoubleVectorProperty>\n"
     << "      <Hints>\n        <ShowInMenu category=\"SDF\"/>\n"
     << "        <!-- the output is the SDF's box: show the traced surface, not the box -->\n"
     << "        <RepresentationType view=\"RenderView\" type=\"SDF Surface\"/>\n"
     << "      </Hints>\n    </SourceProxy>\n\n";
}

// What every primitive source shares: its node colour.
const char* const Base = R"XML(  <ProxyGroup name="sdftrace_bases">
    <SourceProxy name="SDFPrimitiveBase" class="vtkSDFPrimitiveSource">
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
)XML";
}

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: sdftrace_primitive_proxies OUTPUT.xml\n");
    return 2;
  }
  std::ostringstream os;
  os << "<!-- Generated by sdftrace_primitive_proxies from the primitives' declarations\n"
        "     (vtkSDFPrimitive); do not edit. -->\n<ServerManagerConfiguration>\n"
     << Base << "  <ProxyGroup name=\"sources\">\n";
  vtkNew<vtkStringArray> types;
  vtkSDFNodeFactory::GetNodeTypes(types);
  int count = 0;
  for (vtkIdType i = 0; i < types->GetNumberOfValues(); ++i)
  {
    auto node = vtk::TakeSmartPointer(vtkSDFNodeFactory::CreateNode(types->GetValue(i).c_str()));
    if (auto* primitive = vtkSDFPrimitive::SafeDownCast(node))
    {
      WriteProxy(os, primitive);
      ++count;
    }
  }
  os << "  </ProxyGroup>\n</ServerManagerConfiguration>\n";
  const std::string path = argv[1];
  const std::string text = os.str();
  std::string why = count == 0 ? "no primitive is registered" : "";
  if (!why.empty() || !vtkSDFAtomicFile::WriteBytes(text.data(), text.size(), path, why))
  {
    std::fprintf(
      stderr, "sdftrace_primitive_proxies: cannot write %s: %s\n", path.c_str(), why.c_str());
    return 1;
  }
  return 0;
}
