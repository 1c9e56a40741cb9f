// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkSLIMTreeDataCache.h
 * @brief Data derived from a SLIM tree, shared by everything that derives the same data
 *        from the same tree (header only).
 *
 * Several mappers or cuts of one tree (the levels of vtkSLIMMapper::AddLevelsToLODProp3D,
 * several views) would each hold a copy of what they read from it. Get() hands them one:
 * the data built for the same tree object as it is now (its MTime) and the same key,
 * while someone still holds it (the cache keeps only weak references), or a new build.
 * A tree changed in place must be Modified() (VTK's convention). Thread-safe; the build
 * runs outside the lock.
 */
#ifndef vtkSLIMTreeDataCache_h
#define vtkSLIMTreeDataCache_h

#include "vtkPolyData.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

#include <algorithm> // for std::remove_if
#include <memory>    // for std::shared_ptr
#include <mutex>     // for std::mutex
#include <vector>    // for std::vector

template<class T>
class vtkSLIMTreeDataCache
{
public:
  /**
   * The data of `tree` for `key` (what tells variants apart, e.g. a culling radius):
   * shared, or `build()` (a std::shared_ptr<T>; nullptr on failure, not cached).
   */
  template<class Build>
  std::shared_ptr<const T> Get(vtkPolyData* tree, double key, Build&& build)
  {
    const vtkMTimeType time = tree->GetMTime();
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Entries.erase(std::remove_if(this->Entries.begin(),
                            this->Entries.end(),
                            [](const Entry& e) { return !e.Tree || e.Data.expired(); }),
        this->Entries.end());
      for (const Entry& e : this->Entries)
      {
        if (e.Tree == tree && e.Time == time && e.Key == key)
        {
          if (auto data = e.Data.lock())
          {
            return data;
          }
        }
      }
    }
    std::shared_ptr<const T> data = build();
    if (data)
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Entries.push_back({ tree, time, key, data });
    }
    return data;
  }

private:
  struct Entry
  {
    vtkWeakPointer<vtkPolyData> Tree;
    vtkMTimeType Time;
    double Key;
    std::weak_ptr<const T> Data;
  };
  std::mutex Mutex;
  std::vector<Entry> Entries;
};

#endif
// VTK-HeaderTest-Exclude: vtkSLIMTreeDataCache.h
