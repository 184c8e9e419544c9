#include "sprout/extension/pagmo_module.hpp"

#ifdef SPROUT_PAGMO_MODULE_FILE
#include <bit>

#include "sprout/base/module_loader.hpp"
#else
// A static build: defined when the program links the module, null otherwise.
extern "C" __attribute__((weak)) void sprout_pagmo_add_seeders(sprout::SeederRegistry& registry);
#endif

namespace sprout {
namespace {

using AddSeeders = void (*)(SeederRegistry&);

AddSeeders entry_point() {
#ifdef SPROUT_PAGMO_MODULE_FILE
  // A failed load throws out of the initialisation, so the next call tries again.
  static const AddSeeders entry = std::bit_cast<AddSeeders>(
      module_symbol(SPROUT_PAGMO_MODULE_FILE, SPROUT_PAGMO_SEEDERS_SYMBOL, "pagmo2 support"));
  return entry;
#else
  return &sprout_pagmo_add_seeders;
#endif
}

}  // namespace

bool pagmo_seeders_available() {
#ifdef SPROUT_PAGMO_MODULE_FILE
  return true;
#else
  return &sprout_pagmo_add_seeders != nullptr;
#endif
}

void add_pagmo_seeders(SeederRegistry& registry) {
  if (pagmo_seeders_available()) entry_point()(registry);
}

}  // namespace sprout
