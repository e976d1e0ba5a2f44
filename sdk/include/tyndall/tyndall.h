// Tyndall: physically based volumetric light scattering by polygonal light volumes.
// The one header an engine includes; see docs/ for the integration guide.
#pragma once

#include "tyndall/backend.h"
#include "tyndall/context.h"
#include "tyndall/gpu_constants.h"
#include "tyndall/light.h"
#include "tyndall/medium.h"
#include "tyndall/medium_model.h"
#include "tyndall/postprocess.h"
#include "tyndall/presets.h"
#include "tyndall/shadow_map.h"
#include "tyndall/status.h"
#include "tyndall/types.h"
#include "tyndall/validation.h"
#include "tyndall/version.h"
#include "tyndall/viewer.h"
#include "tyndall/volume.h"
