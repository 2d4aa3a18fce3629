// ssi, sequential single-item auctions from the literature (docs/model.md#allocators-beyond-the-study):
// the auctioneer and its robots are in sim/ssi.cc.
#include "sim/allocator_registry.h"
#include "sim/ssi.h"

namespace dta {

AllocatorInfo ssi_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Ssi,
      .name = "ssi",
      .aliases = {},
      .label = "SSI",
      .description = "sequential single-item auctions of marginal route costs, central auctioneer",
      .reference = "docs/model.md#allocators-beyond-the-study",
      .options = {},
      .make_agent = make_ssi_agent,
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Auctioneer>();
      },
  };
}

}  // namespace dta
