#include "tvsolve/report/figure.hpp"

#include <stdexcept>

namespace tvsolve::report {

void DataTable::add_row(std::vector<double> row) {
  if (row.size() != columns.size())
    throw std::invalid_argument("data table: a row of " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

}  // namespace tvsolve::report
