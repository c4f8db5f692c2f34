#pragma once
// Everything a program needs to build and step a Tumble world.

#include "tumble/body.h"
#include "tumble/body_id.h"
#include "tumble/collision/shape.h"
#include "tumble/contact_cache.h"
#include "tumble/error.h"
#include "tumble/integrators.h"
#include "tumble/mass_properties.h"
#include "tumble/math.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"
#include "tumble/world_settings.h"
