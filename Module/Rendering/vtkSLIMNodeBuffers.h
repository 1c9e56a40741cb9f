// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMNodeBuffers
 * @brief   vtkSLIMMapper's node data on the GPU: one vertex per node, the level texture.
 *
 * Every node of the tree stays resident: its centre (relative to the tree's centre, as
 * floats), radius, ten coefficients and colouring value are vertex attributes (`vertexMC`,
 * `radiusMC`, `coefA`, `coefB`, `coefC`, `scalarMC`) of the mapper's VBO group; a frame
 * draws a subset through an index list. The float copies are shared by all the mappers of
 * one tree object (vtkSLIMTreeDataCache, keyed by the tree and its MTime), and with them
 * the GPU buffers (the render window's VBO cache is keyed by array). The per-node levels
 * (the LEVEL display mode) are a buffer texture, created on first use. Trees with sharp
 * nodes (docs/sharp-features.md) have two more buffer textures, created on first use:
 * per node its row of sharp coefficients (-1: smooth), per sharp node its two extra
 * quadrics and kind (vtkSLIMSharp.glsl); trees without sharp nodes have neither.
 *
 * @sa vtkSLIMMapper vtkSLIMTreeDataCache
 */
#ifndef vtkSLIMNodeBuffers_h
#define vtkSLIMNodeBuffers_h

#include "vtkSLIMRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"        // for vtkSmartPointer
#include "vtkType.h"                // for vtkIdType

#include <memory> // for std::shared_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkFloatArray;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexBufferObjectGroup;
class vtkPolyData;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class VTKSLIMRENDERING_EXPORT vtkSLIMNodeBuffers
{
public:
  vtkSLIMNodeBuffers();
  ~vtkSLIMNodeBuffers();

  /**
   * Cache the node attributes of `tree` in `vbos` and build them. `scalars` (or nullptr)
   * colours the nodes: component `component`, or its magnitude for -1. Returns false, with
   * `error` set, when the tree lacks the SLIM arrays or is too large.
   */
  bool Build(vtkPolyData* tree,
    vtkDataArray* scalars,
    int component,
    vtkOpenGLVertexBufferObjectGroup* vbos,
    vtkRenderer* ren,
    std::string& error);

  /** Forget the built tree (the next frame builds again). */
  void Reset();
  /** Free the level and radius textures. */
  void ReleaseGraphicsResources(vtkWindow* win);

  /** The level texture (a buffer texture of one float per node), created on first use. */
  vtkTextureObject* GetLevelTexture(vtkOpenGLRenderWindow* win);
  /** The radius texture (a buffer texture of each node's support radius R, in the
   * uploaded coordinates), created on first use: the blend of hits' peel (vtkSLIMRefineFS). */
  vtkTextureObject* GetRadiusTexture(vtkOpenGLRenderWindow* win);

  /** Whether the built tree has sharp nodes (the billboard shaders need SLIM_SHARP). */
  bool HasSharpNodes() const;
  /**
   * The sharp nodes' buffer textures (vtkSLIMSharp.glsl's slimSharpIndex and
   * slimSharpCoefficients), created on first use; false for trees without sharp nodes.
   */
  bool GetSharpTextures(vtkOpenGLRenderWindow* win,
    vtkTextureObject*& index,
    vtkTextureObject*& coefficients);
  /**
   * Reorder the node ids `ids` smooth nodes first, sharp nodes after them, each in their
   * order (a stable partition), so that each kind is one range drawn with its own program;
   * returns the number of smooth nodes (all of them for trees without sharp nodes).
   */
  size_t SmoothNodesFirst(std::vector<unsigned int>& ids) const;

  /**
   * Of the nodes `ids`: the box of their spheres and of their centres (shifted
   * coordinates), and their largest radius.
   */
  void ComputeBounds(const std::vector<unsigned int>& ids,
    double sphereBounds[6],
    double centerBounds[6],
    double& maxRadius) const;

  vtkIdType GetNumberOfNodes() const { return this->NumberOfNodes; }
  /** The tree's centre: uploaded centres are relative to it. */
  const double* GetShift() const;
  /** The deepest level of the tree. */
  float GetMaximumLevel() const;

private:
  vtkSLIMNodeBuffers(const vtkSLIMNodeBuffers&) = delete;
  void operator=(const vtkSLIMNodeBuffers&) = delete;

  struct NodeArrays;
  std::shared_ptr<const NodeArrays> Nodes;
  vtkSmartPointer<vtkFloatArray> NodeScalars;
  vtkSmartPointer<vtkOpenGLBufferObject> LevelBuffer;
  vtkSmartPointer<vtkTextureObject> LevelTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> RadiusBuffer;
  vtkSmartPointer<vtkTextureObject> RadiusTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> SharpBuffers[2];
  vtkSmartPointer<vtkTextureObject> SharpTextures[2];
  vtkIdType NumberOfNodes = 0;
};

#endif
