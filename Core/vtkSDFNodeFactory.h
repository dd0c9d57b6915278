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

class vtkSDFNode;
class vtkStringArray;

class SDFTRACECORE_EXPORT vtkSDFNodeFactory : public vtkObject
{
public:
  static vtkSDFNodeFactory* New();
  vtkTypeMacro(vtkSDFNodeFactory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A new node of the given type (the caller owns the reference), or nullptr. */
  VTK_NEWINSTANCE static vtkSDFNode* CreateNode(const char* type);

  /** Fills names with every known node type. */
  static void GetNodeTypes(vtkStringArray* names);

protected:
  vtkSDFNodeFactory() = default;
  ~vtkSDFNodeFactory() override = default;

private:
  vtkSDFNodeFactory(const vtkSDFNodeFactory&) = delete;
  void operator=(const vtkSDFNodeFactory&) = delete;
};

#endif
