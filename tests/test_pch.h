// The precompiled header of every test executable (tests/CMakeLists.txt, candela_add_test): the
// headers most test files include. GoogleTest, nlohmann/json and candela's scene, job and
// acceleration headers are about 150 000 of the 178 000 lines a test file compiles; parsing them
// once per build instead of once per file cuts the time CI spends compiling the tests by about
// a fifth (docs/PERFORMANCE.md, "Build and CI time"). Each test file still includes what it uses.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "candela/core/error.h"
#include "candela/core/rng.h"
#include "candela/geometry/accel.h"
#include "candela/image/image_io.h"
#include "candela/job/render_job.h"
#include "candela/scene/scene.h"
#include "candela/scene/scene_json.h"
