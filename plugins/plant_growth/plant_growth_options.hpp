#pragma once
// The plant-growth seeders' options (`sprout list`, `--set`), declared once on the structs the
// seeder is built from: the growth parameters and the strategy switches. `mspgpp` and `pgpp`
// declare the same options and differ only in the switches' defaults (their presets).
#include "plant_growth/growth.hpp"
#include "plant_growth/plant_growth_seeder.hpp"
#include "sprout/pipeline/option_table.hpp"

namespace sprout::plant_growth {

// What the options set: a PlantGrowthSeeder is built from the two.
struct PlantGrowthConfig {
  GrowthParams growth;
  Strategies strategies;
};

// Every switch on but bezier (the paper's MSPGPP with sprout's extensions).
PlantGrowthConfig mspgpp_preset();
// Every switch off (the original PGPP).
PlantGrowthConfig pgpp_preset();

// The growth options (eqs. 13-17, steps 3), then the seven switches, with preset's defaults.
OptionTable<PlantGrowthConfig> plant_growth_options(const PlantGrowthConfig& preset);

}  // namespace sprout::plant_growth
