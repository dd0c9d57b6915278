/**
 * @class   vtkSDFNodeFactory
 * @brief   Creates SDF nodes from their JSON type names ("sphere", "twist", ...).
 *
 * Used by vtkSDFSceneIO when reading scenes; GetNodeTypes() lists every known type.
 */
#ifndef vtkSDFNodeFactory_h
#define vtkSDFNodeFactory_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"
#include "vtkSDFClassMacros.h" // vtkSDFObjectClassMacro

class vtkSDFNode;
class vtkStringArray;

class SDFTRACECORE_EXPORT vtkSDFNodeFactory : public vtkObject
{
  vtkSDFObjectClassMacro(vtkSDFNodeFactory);

public:
  /** A new node of the given type (the caller owns the reference), or nullptr. */
  VTK_NEWINSTANCE static vtkSDFNode* CreateNode(const char* type);

  /** Fills names with every known node type. */
  static void GetNodeTypes(vtkStringArray* names);
};

#endif
