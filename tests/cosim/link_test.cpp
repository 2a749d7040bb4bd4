#include "cosim/link.h"

#include <vector>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

AgentMessage from(int sender, int step) {
  AgentMessage m;
  m.sender = sender;
  m.sent_step = step;
  m.state.setZero();
  return m;
}

TEST(Link, IdealLinkDeliversTheSameStepToEveryoneButTheSender) {
  Link link(3, LinkOptions{}, 1);
  link.send(from(0, 5), 5);
  EXPECT_TRUE(link.deliver(0, 5).empty());
  ASSERT_EQ(link.deliver(1, 5).size(), 1u);
  ASSERT_EQ(link.deliver(2, 5).size(), 1u);
  EXPECT_TRUE(link.deliver(1, 6).empty());  // delivered once
}

TEST(Link, DelayHoldsMessagesForThatManySteps) {
  Link link(2, LinkOptions{2, 0.0}, 1);
  link.send(from(0, 0), 0);
  EXPECT_TRUE(link.deliver(1, 0).empty());
  EXPECT_TRUE(link.deliver(1, 1).empty());
  const auto got = link.deliver(1, 2);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sent_step, 0);
}

TEST(Link, OnlyTheNewestMessageOfASenderIsDelivered) {
  Link link(2, LinkOptions{1, 0.0}, 1);
  link.send(from(0, 0), 0);
  link.send(from(0, 1), 1);
  const auto got = link.deliver(1, 3);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sent_step, 1);
}

TEST(Link, LossRateMatchesTheProbabilityAndIsSeeded) {
  auto losses = [](uint64_t seed) {
    Link link(2, LinkOptions{0, 0.3}, seed);
    int lost = 0;
    for (int k = 0; k < 10000; ++k) {
      link.send(from(0, k), k);
      lost += link.deliver(1, k).empty();
    }
    return lost;
  };
  const int a = losses(7);
  EXPECT_NEAR(a / 10000.0, 0.3, 0.02);
  EXPECT_EQ(a, losses(7));
  EXPECT_NE(a, losses(8));
}

// Losses of one channel over many steps: the fraction lost and the mean length of a loss run.
struct LossRuns {
  double fraction = 0, mean_run = 0;
  std::vector<bool> pattern;
};

LossRuns lossRuns(const LinkOptions& options, uint64_t seed, int steps = 20000) {
  Link link(2, options, seed);
  LossRuns r;
  int lost = 0, runs = 0;
  for (int k = 0; k < steps; ++k) {
    link.send(from(0, k), k);
    const bool gone = link.deliver(1, k).empty();
    lost += gone;
    runs += gone && (r.pattern.empty() || !r.pattern.back());
    r.pattern.push_back(gone);
  }
  r.fraction = static_cast<double>(lost) / steps;
  r.mean_run = runs ? static_cast<double>(lost) / runs : 0;
  return r;
}

TEST(Link, BurstsKeepTheLossFractionAndHaveTheMeanLength) {
  const LossRuns r = lossRuns(LinkOptions{0, 0.2, 4.0}, 5);
  EXPECT_NEAR(r.fraction, 0.2, 0.03);
  EXPECT_NEAR(r.mean_run, 4.0, 0.4);
  // Independent losses at the same rate come in runs of 1 / (1 - p) = 1.25.
  EXPECT_NEAR(lossRuns(LinkOptions{0, 0.2, 0.0}, 5).mean_run, 1.25, 0.1);
}

TEST(Link, BurstsAreSeeded) {
  EXPECT_EQ(lossRuns(LinkOptions{0, 0.3, 3.0}, 9, 2000).pattern,
            lossRuns(LinkOptions{0, 0.3, 3.0}, 9, 2000).pattern);
  EXPECT_NE(lossRuns(LinkOptions{0, 0.3, 3.0}, 9, 2000).pattern,
            lossRuns(LinkOptions{0, 0.3, 3.0}, 10, 2000).pattern);
}

TEST(Link, NoLossProbabilityNoBursts) {
  EXPECT_EQ(lossRuns(LinkOptions{0, 0.0, 5.0}, 3, 2000).fraction, 0.0);
}

TEST(Link, SilencedAgentNeitherSendsNorReceives) {
  Link link(3, LinkOptions{}, 1);
  link.silence(2);
  link.send(from(2, 0), 0);
  link.send(from(0, 0), 0);
  EXPECT_TRUE(link.deliver(2, 0).empty());
  const auto got = link.deliver(1, 0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sender, 0);
}

TEST(Link, DeliversOnePerSenderInSenderOrderWithTheWholeMessage) {
  Link link(4, LinkOptions{1, 0.0}, 1, 3);
  for (int sender : {3, 0, 2}) {
    AgentMessage m = from(sender, 4);
    m.plan = guidance::ControlSequence::Constant(2, 3, sender + 0.5);
    m.has_track = true;
    m.track.x.setConstant(sender);
    link.send(m, 4);
  }
  const auto got = link.deliver(1, 5);
  ASSERT_EQ(got.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const int sender = std::vector<int>{0, 2, 3}[i];
    EXPECT_EQ(got[i]->sender, sender);
    EXPECT_EQ(got[i]->plan, guidance::ControlSequence::Constant(2, 3, sender + 0.5));
    EXPECT_TRUE(got[i]->has_track);
    EXPECT_EQ(got[i]->track.x, tracking::TargetVector::Constant(sender));
  }
}

TEST(Link, AReceiverThatDoesNotCollectEveryStepStillGetsTheNewest) {
  // More messages pile up than a team that collects every step ever has in flight.
  Link link(2, LinkOptions{}, 1, 2);
  for (int k = 0; k < 10; ++k) link.send(from(0, k), k);
  const auto got = link.deliver(1, 9);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sent_step, 9);
  EXPECT_TRUE(link.deliver(1, 10).empty());  // the older ones left the link with it
}

TEST(Link, AMessageNotYetCollectedWhenItsRingEntryIsReusedIsNotLost) {
  // Delay 1: two ring entries per sender. The sender skips step 1, so the step-2 message takes
  // the entry of the step-0 one, which arrived at step 1 but was not collected yet.
  Link link(2, LinkOptions{1, 0.0}, 1, 2);
  link.send(from(0, 0), 0);
  link.send(from(0, 2), 2);
  const auto got = link.deliver(1, 2);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sent_step, 0);
  EXPECT_TRUE(link.deliver(1, 2).empty());
  const auto next = link.deliver(1, 3);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0]->sent_step, 2);
}

TEST(Link, ASilencedReceiverDropsWhatWasOnItsWayButItsOwnMessagesStillArrive) {
  Link link(2, LinkOptions{2, 0.0}, 1, 2);
  link.send(from(0, 0), 0);
  link.send(from(1, 0), 0);
  link.silence(1);
  EXPECT_TRUE(link.deliver(1, 2).empty());
  const auto got = link.deliver(0, 2);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->sender, 1);
}

}  // namespace
}  // namespace standoff::cosim
