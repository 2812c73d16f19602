// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "main.h"

int main(int argc, char** argv)
{
  return arap_deform_main(argc, argv);
}
