// The test binaries' precompiled headers: the common set and GoogleTest.
#include "common.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
