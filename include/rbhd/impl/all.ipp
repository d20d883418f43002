// Every template definition of rbhd: include once per scalar to instantiate (see src/instantiate.hpp).
#pragma once

#include "rbhd/impl/achievable.ipp"
#include "rbhd/impl/contact.ipp"
#include "rbhd/impl/domain.ipp"
#include "rbhd/impl/flow.ipp"
#include "rbhd/impl/guard.ipp"
#include "rbhd/impl/guard_search.ipp"
#include "rbhd/impl/linear.ipp"
#include "rbhd/impl/lp.ipp"
#include "rbhd/impl/model.ipp"
#include "rbhd/impl/modes.ipp"
#include "rbhd/impl/polyhedral.ipp"
#include "rbhd/impl/qp.ipp"
#include "rbhd/impl/reset.ipp"
#include "rbhd/impl/scope.ipp"
#include "rbhd/impl/trend.ipp"
