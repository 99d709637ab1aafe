// The [shooting] table that ECMS and PMP share: one section, so that both read the same values.
#pragma once

#include <memory>

#include "dpem/controllers/settings.hpp"

namespace dpem::controllers::detail {

std::shared_ptr<const ParameterSection> ShootingSection();

}  // namespace dpem::controllers::detail
