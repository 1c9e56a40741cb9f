// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSLIMTorusSource
 * @brief   Oriented points on a (bumpy) torus: the project's generated fitting input.
 *
 * The one torus point generator of the tests, the benchmarks, the examples and `Data/`.
 * The surface is a torus about the z axis through the origin, ring radius R
 * (MajorRadius), with a tube radius that may vary with two fixed bump patterns:
 *
 *   r(u, v) = r0 (1 + BumpAmplitude sin(5u) cos(3v) + DetailAmplitude sin(48u) sin(20v))
 *   p(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v),   r0 = MinorRadius.
 *
 * Normals are exact and outward: with the plain torus' normal n0 = (cos v cos u,
 * cos v sin u, sin v) and its unit tangents t_u, t_v, the normal of p is
 * n0 - (r_u / (R + r cos v)) t_u - (r_v / r) t_v, normalised (r_u, r_v: the partial
 * derivatives of r).
 *
 * Sampling:
 * - SAMPLING_RANDOM: NumberOfPoints points, uniform in area on the plain torus by
 *   rejection of (u, v) (the bumps are a small perturbation of that density), drawn from
 *   a std::mt19937_64 seeded with Seed.
 * - SAMPLING_GRID: a staggered grid of nu x nv points, nv = max(8, round(sqrt(N r0 / R))),
 *   nu = max(8, N / nv) (about N = NumberOfPoints), v = 2 pi (j + 1/2) / nv and
 *   u = 2 pi (i + (j mod 2) / 2) / nu: odd rings shifted by half a step.
 *
 * With Noise s > 0 every point moves by s g along its normal, g a standard normal number
 * of the same generator. One such number is drawn for every point whatever Noise is, so
 * the same seed gives the same surface points with and without noise.
 *
 * Output: double points, a unit double `Normals` point array (the active normals) and one
 * vertex cell per point, as vtkSLIMPointCloudReader gives them.
 *
 * @warning The output depends on the C++ standard library's std::mt19937_64 (fixed by the
 * standard) and std::uniform_real_distribution / std::normal_distribution (not fixed by
 * it): a given seed gives the same points with one library (libstdc++ on Debian 12).
 *
 * @sa vtkSLIMFitter, vtkSLIMPointCloudReader
 */
#ifndef vtkSLIMTorusSource_h
#define vtkSLIMTorusSource_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSLIMCoreModule.h" // For export macro

class VTKSLIMCORE_EXPORT vtkSLIMTorusSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSLIMTorusSource* New();
  vtkTypeMacro(vtkSLIMTorusSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** How the points are placed (see the class description). */
  enum Samplings
  {
    SAMPLING_RANDOM = 0,
    SAMPLING_GRID = 1
  };

  ///@{
  /** Ring radius R (> 0). Default 1. */
  vtkSetClampMacro(MajorRadius, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(MajorRadius, double);
  ///@}

  ///@{
  /** Tube radius r0 (> 0; the tube must not cross the axis: r0 < R). Default 0.35. */
  vtkSetClampMacro(MinorRadius, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(MinorRadius, double);
  ///@}

  ///@{
  /** Points (random) or the grid's target size (grid). Default 20000. */
  vtkSetClampMacro(NumberOfPoints, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(NumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /** Placement of the points. Default SAMPLING_RANDOM. */
  vtkSetClampMacro(Sampling, int, SAMPLING_RANDOM, SAMPLING_GRID);
  vtkGetMacro(Sampling, int);
  void SetSamplingToRandom() { this->SetSampling(SAMPLING_RANDOM); }
  void SetSamplingToGrid() { this->SetSampling(SAMPLING_GRID); }
  ///@}

  ///@{
  /** Seed of the random generator (positions in random sampling, and noise). Default 1. */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Relative amplitudes of the tube radius' low-frequency bumps sin(5u) cos(3v) and fine
   * detail sin(48u) sin(20v). Default 0 (a plain torus). The tube radius must stay
   * positive: BumpAmplitude + DetailAmplitude < 1.
   */
  vtkSetClampMacro(BumpAmplitude, double, 0.0, 0.5);
  vtkGetMacro(BumpAmplitude, double);
  vtkSetClampMacro(DetailAmplitude, double, 0.0, 0.5);
  vtkGetMacro(DetailAmplitude, double);
  ///@}

  ///@{
  /** Standard deviation of the offsets along the normals, in model units. Default 0. */
  vtkSetClampMacro(Noise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Noise, double);
  ///@}

  /**
   * The surface point and its outward unit normal at parameters (u, v), for this source's
   * radii and bumps (no noise).
   */
  void EvaluateSurface(double u, double v, double point[3], double normal[3]) const;

protected:
  vtkSLIMTorusSource();
  ~vtkSLIMTorusSource() override = default;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double MajorRadius = 1.0;
  double MinorRadius = 0.35;
  vtkIdType NumberOfPoints = 20000;
  int Sampling = SAMPLING_RANDOM;
  unsigned int Seed = 1;
  double BumpAmplitude = 0.0;
  double DetailAmplitude = 0.0;
  double Noise = 0.0;

private:
  vtkSLIMTorusSource(const vtkSLIMTorusSource&) = delete;
  void operator=(const vtkSLIMTorusSource&) = delete;
};

#endif
