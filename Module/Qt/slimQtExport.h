// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
/** @file slimQtExport.h @brief Symbol visibility of the SLIM::Qt library. */
#ifndef slimQtExport_h
#define slimQtExport_h

#if defined(SLIMQT_BUILDING)
#define SLIMQT_EXPORT __attribute__((visibility("default")))
#else
#define SLIMQT_EXPORT
#endif

#endif
