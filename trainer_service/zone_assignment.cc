#include "trainer_service/zone_assignment.h"

#include <cstdint>

#include "core/util/zone_id.h"

namespace plugtherm::trainer {
namespace {

uint64_t Score(const std::string& trainer, const std::string& zone) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  auto eat = [&h](unsigned char c) { h = (h ^ c) * 1099511628211ull; };
  for (unsigned char c : trainer) eat(c);
  eat('/');  // "a" + "bc" and "ab" + "c" must score apart
  for (unsigned char c : zone) eat(c);
  // FNV's low bits follow the last bytes closely; splitmix64's finaliser spreads them.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

}  // namespace

Status ValidateTrainerId(const std::string& id) {
  if (Status s = ValidateZoneId(id); !s.ok())
    return Status::InvalidArgument("trainer id '" + id + "' breaks the zone-id rule (" + s.message() + ")");
  return Status::Ok();
}

const std::string& OwnerOf(const std::string& zone, const std::vector<std::string>& trainers) {
  const std::string* best = &trainers.front();
  uint64_t best_score = Score(*best, zone);
  for (const std::string& t : trainers) {
    const uint64_t s = Score(t, zone);
    // Ties (only for equal ids, in practice) go to the smaller id, whatever the order.
    if (s > best_score || (s == best_score && t < *best)) {
      best = &t;
      best_score = s;
    }
  }
  return *best;
}

}  // namespace plugtherm::trainer
