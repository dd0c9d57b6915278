/**
 * @class   vtkSDFFromImplicitFunction
 * @brief   Converts VTK's own implicit functions into SDF node trees.
 *
 * vtkSphere, vtkBox, vtkPlane, vtkCylinder and vtkImplicitBoolean (union, intersection,
 * difference) trees become the equivalent exact SDF nodes, so the mapper traces them
 * and every filter samples true distances. Where VTK's value is not a distance it is
 * replaced by one with the same zero set and sign (vtkSphere returns |x-c|^2 - r^2; the
 * node returns |x-c| - r). A function's linear Transform becomes a vtkSDFAffine node.
 *
 * Input: a vtkImplicitFunction. Output: a new node (the caller owns it) or nullptr with
 * the reason in GetLastError() for functions that have no SDF equivalent (use
 * vtkSDFImplicitFunction for those).
 */
#ifndef vtkSDFFromImplicitFunction_h
#define vtkSDFFromImplicitFunction_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"
#include "vtkSDFClassMacros.h" // vtkSDFObjectClassMacro

#include <string> // std::string

class vtkImplicitFunction;
class vtkSDFNode;

class SDFTRACECORE_EXPORT vtkSDFFromImplicitFunction : public vtkObject
{
  vtkSDFObjectClassMacro(vtkSDFFromImplicitFunction);

public:
  /** The SDF of f, or nullptr (see GetLastError()). */
  VTK_NEWINSTANCE vtkSDFNode* Convert(vtkImplicitFunction* f);

  /** Why the last Convert() failed. */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSDFNode* ConvertShape(vtkImplicitFunction* f);

  std::string LastError;
};

#endif
