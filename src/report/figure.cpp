#include "tvsolve/report/figure.hpp"

#include <stdexcept>

namespace tvsolve::report {

void DataTable::add_row(std::vector<double> row) {
  if (row.size() != columns.size())
    throw std::invalid_argument("data table: a row of " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

Figure make_figure(std::string file, std::string title, std::string caption, int columns,
                   int cell_width, int cell_height) {
  Figure f;
  f.file = std::move(file);
  f.title = std::move(title);
  f.caption = std::move(caption);
  f.columns = columns;
  f.cell_width = cell_width;
  f.cell_height = cell_height;
  return f;
}

}  // namespace tvsolve::report
