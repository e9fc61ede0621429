// The leaves and their votes: back to back (leaf k's votes right after leaf k - 1's), each
// leaf's part among the forest's parts, its votes' joints increasing (at most one vote per
// joint), weights above 0 and offsets within +-4000 mm (so a vote stays inside int16).
#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {
namespace {

constexpr int16_t kMaxOffsetMm = 4000;

bool offset_in_range(const int16_t o[3]) {
  for (int c = 0; c < 3; ++c) {
    if (o[c] < -kMaxOffsetMm || o[c] > kMaxOffsetMm) return false;
  }
  return true;
}

// Why the votes of leaf `l` are wrong (nullptr: they are right).
const char* votes_fault(const JointVote* votes, const TreeLeaf& l) {
  int32_t last_joint = -1;
  for (uint32_t i = 0; i < l.vote_count; ++i) {
    const JointVote& v = votes[l.first_vote + i];
    if (v.joint >= kJointCount || int32_t{v.joint} <= last_joint) {
      return "vote joints are not increasing joints below 20";
    }
    if (v.weight_q8 == 0) return "a vote of weight 0";
    if (!offset_in_range(v.offset_mm)) return "a vote offset beyond 4000 mm";
    last_joint = v.joint;
  }
  return nullptr;
}

}  // namespace

bool check_leaves(Opening& o) {
  container::SectionBytes leaves;
  if (!o.require(kSectionLeaves, o.view.leaf_count, &leaves)) return false;
  const TreeLeaf* all = reinterpret_cast<const TreeLeaf*>(leaves.data);
  // The votes section is checked against the leaves' total, so find it first.
  const container::SectionBytes votes = container::find_section(o.view.file, kSectionVotes);
  const JointVote* vote_records = reinterpret_cast<const JointVote*>(votes.data);
  uint32_t vote_end = 0;
  for (uint32_t k = 0; k < leaves.count; ++k) {
    const TreeLeaf& l = all[k];
    const char* fault = nullptr;
    if (l.first_vote != vote_end) {
      fault = "its votes do not follow the previous leaf's";
    } else if (l.vote_count > kJointCount) {
      fault = "more than 20 votes";
    } else if (l.part >= o.view.settings->part_count || l.part_q8 == 0 || l.reserved != 0) {
      fault = "part past the parts, share 0 or a reserved byte not 0";
    } else if (uint64_t{vote_end} + l.vote_count > votes.count) {
      fault = "votes past the votes section";
    } else {
      fault = votes_fault(vote_records, l);
    }
    if (fault) {
      o.refuse_in(kSectionLeaves).add("leaf ").add(k).add(": ").add(fault);
      return false;
    }
    vote_end += l.vote_count;  // at most 20 per leaf, below 2^24 leaves: no overflow
  }
  if (vote_end == 0) {
    o.refuse_in(kSectionLeaves).add("no leaf casts a vote: the forest places no joint");
    return false;
  }
  container::SectionBytes checked;
  if (!o.require(kSectionVotes, vote_end, &checked)) return false;
  o.view.leaves = all;
  o.view.votes = vote_records;
  o.view.vote_count = vote_end;
  return true;
}

}  // namespace puppet::rt::tracker
