#ifdef SPROUT_HAVE_PAGMO
#include "pagmo_loader.hpp"

#ifndef SPROUT_PAGMO_LINKED
#include <bit>

#include "sprout/base/module_loader.hpp"
#endif

namespace sprout::cli {
namespace {

const pagmo_adapter::PagmoOperations& load_pagmo() {
#ifdef SPROUT_PAGMO_LINKED
  return *sprout_pagmo_operations();
#else
  using Entry = const pagmo_adapter::PagmoOperations* (*)();
  return *std::bit_cast<Entry>(
      module_symbol(SPROUT_PAGMO_MODULE_FILE, SPROUT_PAGMO_ENTRY_SYMBOL, "pagmo2 support"))();
#endif
}

}  // namespace

const pagmo_adapter::PagmoOperations& pagmo_operations() {
  // A failed load throws out of the initialisation, so the next call tries again.
  static const pagmo_adapter::PagmoOperations& operations = load_pagmo();
  return operations;
}

}  // namespace sprout::cli
#endif
