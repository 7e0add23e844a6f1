// Each reproduction's results as data (reproductions.hpp's ReproductionData), for the registry.
// The results are moved from: their traces go to the records.
#pragma once

#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/experiments/zoo.hpp"

namespace tvsolve::experiments {

ReproductionData data_of(Table1Results&& results);
ReproductionData data_of(Puma560Results&& results);
ReproductionData data_of(PandaCloverResults&& results);
ReproductionData data_of(SerialButterflyResults&& results);
ReproductionData data_of(StewartResults&& results);
ReproductionData data_of(ZooResults&& results);

}  // namespace tvsolve::experiments
