#include <doctest/doctest.h>

#include "engine/registry.hpp"

TEST_CASE("registry lists the engines") { CHECK(mdsph::Registry::instance().names().size() == 6); }
