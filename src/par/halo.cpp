#include "vtank/par/halo.hpp"

namespace vtank::par {

void HaloPattern::exchange(std::span<double> data, int n_components) const {
  if (neighbours_.empty()) {
    return;
  }
  const auto nc = static_cast<std::size_t>(n_components);
  std::vector<ExchangeBuffer> buffers(neighbours_.size());
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    const auto &nb = neighbours_[i];
    auto &b = buffers[i];
    b.rank = nb.rank;
    b.send.resize(nb.send_cells.size() * nc);
    b.recv.resize(nb.recv_cells.size() * nc);
    for (std::size_t j = 0; j < nb.send_cells.size(); ++j) {
      const auto c = static_cast<std::size_t>(nb.send_cells[j]);
      for (std::size_t k = 0; k < nc; ++k) {
        b.send[j * nc + k] = data[c * nc + k];
      }
    }
  }
  comm_.neighbour_exchange(buffers);
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    const auto &nb = neighbours_[i];
    for (std::size_t j = 0; j < nb.recv_cells.size(); ++j) {
      const auto c = static_cast<std::size_t>(nb.recv_cells[j]);
      for (std::size_t k = 0; k < nc; ++k) {
        data[c * nc + k] = buffers[i].recv[j * nc + k];
      }
    }
  }
}

} // namespace vtank::par
