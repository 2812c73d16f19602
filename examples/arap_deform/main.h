// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_MAIN_H
#define ARAP_DEFORM_MAIN_H

// The whole tool behind one function, so that test/fuzz/fuzz_arap_deform.cpp can run its input path
// in process: it returns the exit status (doc/arap_deform.md) and never calls exit().
int arap_deform_main(int argc, char** argv);

#endif // ARAP_DEFORM_MAIN_H
