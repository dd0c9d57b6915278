/**
 * @file   vtkSDFNodeJSONKind.h
 * @brief  What a node kind reads and writes of its JSON beyond its declared parameters,
 *         its colour and its children (not installed).
 *
 * The scene reader and writer (vtkSDFNodeReader.h, vtkSDFNodeWriter.h) know parameters,
 * "color", "child" and "children"; everything else is a kind's own, declared in a
 * NodeJSONKind next to the node class (blobs' "centers" in vtkSDFBlobs.cxx, a grid's
 * "field" in vtkSDFGrid.cxx) and registered with vtkSDFNodeFactory, which hands it to
 * the reader and the writer by type. Kinds without extras have an empty NodeJSONKind.
 */
#ifndef vtkSDFNodeJSONKind_h
#define vtkSDFNodeJSONKind_h

#include "vtkSDFJSON.h"

#include <string>
#include <vector>

class vtkSDFNode;

namespace sdftrace
{
class NodeReader;

struct NodeJSONKind
{
  /** What ReadKey() made of a key. */
  enum KeyResult
  {
    DECLINED, ///< not the kind's: the reader reads it as a parameter, colour or child
    READ,
    FAILED ///< the kind reported the fault through NodeReader::Fail()
  };

  /** The kind's own keys, listed after the parameters and "color" in "did you mean" hints. */
  std::vector<std::string> Keys;

  /** Offered every key of the node object but "type", in order, before the reader's own. */
  KeyResult (*ReadKey)(NodeReader& reader, vtkSDFNode* node, const std::string& key,
    const json::Json& value, const std::string& path) = nullptr;

  /** Called once every key is read and before the children; false after a Fail(). */
  bool (*Finish)(NodeReader& reader, vtkSDFNode* node, const json::Json& object,
    const std::string& path) = nullptr;

  /** True for kinds that bound their Lipschitz constant over the child's box. */
  bool NeedsBoundedChild = false;

  /** True for declared parameters that Write() writes rather than the writer, by name. */
  bool (*WritesParameter)(const char* name) = nullptr;

  /** Adds the kind's own keys to the node's object, after its parameters. */
  void (*Write)(vtkSDFNode* node, json::Json& object) = nullptr;
};

/**
 * A new node for a JSON "type" (the caller owns the reference) and its kind, or nullptr:
 * vtkSDFNodeFactory's types, and "grid", which the factory does not list because its
 * values live in field data beside the JSON.
 */
vtkSDFNode* CreateNodeForJSON(const std::string& type, const NodeJSONKind*& kind);

/** The kind of a node type; an empty kind for types without extras or unknown types. */
const NodeJSONKind& FindNodeJSONKind(const std::string& type);

/** Blobs: their centres as "centers": [[x, y, z], ...] (vtkSDFBlobs.cxx). */
const NodeJSONKind& BlobsJSONKind();

/** Grids: the "field" naming the field arrays that hold the values (vtkSDFGrid.cxx). */
const NodeJSONKind& GridJSONKind();
}

#endif
