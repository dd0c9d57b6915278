/**
 * @file   vtkSDFErrorCatcher.h
 * @brief  Collects the errors and warnings VTK objects raise while a scene is read (not
 *         installed).
 *
 * Bad input is reported through the reader's error string and never reaches VTK's output
 * window: the reader observes every node and expression parser it creates and takes the
 * first message each step raised (Take()), reduced to one line.
 */
#ifndef vtkSDFErrorCatcher_h
#define vtkSDFErrorCatcher_h

#include "vtkCallbackCommand.h" // vtkNew<vtkCallbackCommand>
#include "vtkNew.h"
#include "vtkWeakPointer.h"

#include <string>
#include <vector>

class vtkObject;

namespace sdftrace
{
class ErrorCatcher
{
public:
  ErrorCatcher();
  ~ErrorCatcher();
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  /** Catches o's ErrorEvents and WarningEvents from now on (o may die first). */
  void Observe(vtkObject* o);

  /** The first message caught since the last Take(), or an empty string. */
  std::string Take();

  /**
   * The message of a VTK error event's text ("ERROR: In file, line n\nClass (0x...):
   * message\n\n") on one line.
   */
  static std::string CleanMessage(const char* text);

private:
  static void Catch(vtkObject*, unsigned long, void* client, void* callData);

  struct Watch
  {
    vtkWeakPointer<vtkObject> Object;
    unsigned long ErrorTag;
    unsigned long WarningTag;
  };
  vtkNew<vtkCallbackCommand> Command;
  std::vector<Watch> Watched;
  std::string Message;
};
}

#endif
