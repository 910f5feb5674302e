// The number formatting of every layer is common/format.h; this name is kept only until the
// last file that includes it (app/frame_views.cpp) includes common/format.h instead.
#pragma once

#include "common/format.h"
