#include "tcp_box_sampler.hpp"

namespace fibtree::engine::detail {

namespace {

int partialChildOf(const FibrationTree& tree, int node) {
  for (int c : tree.node(node).children)
    if (tree.partialMap(c)) return c;
  return -1;
}

}  // namespace

bool TcpBoxSampler::applies(const FibrationTree& tree, int node) {
  const auto& children = tree.node(node).children;
  if (children.empty() || tree.hasPartialChild(node)) return false;
  for (int c : children)
    if (partialChildOf(tree, c) < 0) return false;
  return true;
}

TcpBoxSampler::TcpBoxSampler(std::shared_ptr<const NodeSampler> restriction, const FibrationTree& tree, int node,
                             double share)
    : restriction_(std::move(restriction)), tree_(tree), node_(node), share_(share) {
  for (int c : tree.node(node).children) boxes_.push_back(partialChildOf(tree, c));
}

bool TcpBoxSampler::sampleOrReject(spaces::Rng& rng, double* out, double* scratch) const {
  if (!(rng.uniform01() < share_)) return restriction_->sampleOrReject(rng, out, scratch);
  tree_.node(node_).space.sampleUniform(rng, out);
  const auto& children = tree_.node(node_).children;
  std::vector<double> tcp;
  for (std::size_t k = 0; k < children.size(); ++k) {
    const spaces::Space& box = tree_.node(boxes_[k]).space;
    tcp.resize(static_cast<std::size_t>(box.storageSize()));
    box.sampleUniform(rng, tcp.data());
    tree_.node(children[k]).space.sampleUniform(rng, scratch);  // the arm's other coordinates
    lifts_.fetch_add(1, std::memory_order_relaxed);
    if (!tree_.partialMap(boxes_[k])->lift(tcp.data(), rng, scratch)) {
      failures_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    tree_.insert(children[k], scratch, out);
  }
  return true;
}

void TcpBoxSampler::sample(spaces::Rng& rng, double* out, double* scratch) const {
  for (int attempt = 0; attempt < 8; ++attempt)
    if (sampleOrReject(rng, out, scratch)) return;
  restriction_->sample(rng, out, scratch);
}

}  // namespace fibtree::engine::detail
