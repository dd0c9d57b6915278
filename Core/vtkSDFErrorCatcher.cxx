#include "vtkSDFErrorCatcher.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"

namespace sdftrace
{
ErrorCatcher::ErrorCatcher()
{
  this->Command->SetCallback(&ErrorCatcher::Catch);
  this->Command->SetClientData(this);
}

ErrorCatcher::~ErrorCatcher()
{
  // The command points at this object: detach it from every object still alive.
  for (Watch& w : this->Watched)
  {
    if (w.Object)
    {
      w.Object->RemoveObserver(w.ErrorTag);
      w.Object->RemoveObserver(w.WarningTag);
    }
  }
}

void ErrorCatcher::Observe(vtkObject* o)
{
  // Weak, because a failed read deletes its partial tree before the catcher goes.
  this->Watched.push_back({ o, o->AddObserver(vtkCommand::ErrorEvent, this->Command),
    o->AddObserver(vtkCommand::WarningEvent, this->Command) });
}

std::string ErrorCatcher::Take()
{
  std::string m;
  m.swap(this->Message);
  return m;
}

std::string ErrorCatcher::CleanMessage(const char* text)
{
  std::string s = text ? text : "";
  size_t start = s.find("): ");
  if (start != std::string::npos)
  {
    s.erase(0, start + 3);
  }
  std::string out;
  for (char c : s)
  {
    char d = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    if (d == ' ' && (out.empty() || out.back() == ' '))
    {
      continue;
    }
    out += d;
  }
  while (!out.empty() && out.back() == ' ')
  {
    out.pop_back();
  }
  return out;
}

void ErrorCatcher::Catch(vtkObject*, unsigned long, void* client, void* callData)
{
  auto* self = static_cast<ErrorCatcher*>(client);
  if (self->Message.empty())
  {
    self->Message = CleanMessage(static_cast<const char*>(callData));
  }
}
}
