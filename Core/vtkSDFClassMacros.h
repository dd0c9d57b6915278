/**
 * @file   vtkSDFClassMacros.h
 * @brief  The skeleton of SDFTrace's vtkObject classes that are not nodes.
 *
 * vtkSDFObjectClassMacro(thisClass) declares New(), the type macro and PrintSelf(), a
 * protected default constructor and destructor and deleted copies: the whole class for
 * a holder of static methods (vtkSDFNodeFactory, vtkSDFSceneIO, ...), where the wrappers
 * need a vtkObject. It leaves the access at private: the class goes on with its own
 * `public:` section. Nodes have vtkSDFNodeClassMacro (vtkSDFNode.h).
 */
#ifndef vtkSDFClassMacros_h
#define vtkSDFClassMacros_h

#include "vtkObject.h"

#define vtkSDFObjectClassMacro(thisClass)                                                          \
public:                                                                                            \
  static thisClass* New();                                                                         \
  vtkTypeMacro(thisClass, vtkObject);                                                              \
  void PrintSelf(ostream& os, vtkIndent indent) override;                                          \
                                                                                                   \
protected:                                                                                         \
  thisClass() = default;                                                                           \
  ~thisClass() override = default;                                                                 \
                                                                                                   \
private:                                                                                           \
  thisClass(const thisClass&) = delete;                                                            \
  void operator=(const thisClass&) = delete

#endif
