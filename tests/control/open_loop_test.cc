#include "control/open_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace snookie::control {
namespace {

Schedule three_pieces() {
  Schedule s;
  for (double start : {0.5, 1.0, 2.0}) {
    SchedulePiece p;
    p.start = start;
    p.forces = Eigen::VectorXd::Constant(6, start);  // tag each piece by its start
    s.pieces.push_back(p);
  }
  return s;
}

TEST(OpenLoop, NothingBeforeTheFirstPiece) {
  const Schedule s = three_pieces();
  EXPECT_EQ(piece_at(s, 0.0), nullptr);
  EXPECT_EQ(piece_at(s, 0.4999), nullptr);
  EXPECT_EQ(piece_at(s, -1.0), nullptr);
  EXPECT_EQ(piece_at(Schedule{}, 3.0), nullptr);  // an empty schedule never has a piece
}

TEST(OpenLoop, StartTimeBelongsToTheNewPiece) {
  const Schedule s = three_pieces();
  EXPECT_EQ(piece_at(s, 0.5), &s.pieces[0]);
  EXPECT_EQ(piece_at(s, 0.75), &s.pieces[0]);
  EXPECT_EQ(piece_at(s, std::nextafter(1.0, 0.0)), &s.pieces[0]);
  EXPECT_EQ(piece_at(s, 1.0), &s.pieces[1]);
  EXPECT_EQ(piece_at(s, std::nextafter(2.0, 0.0)), &s.pieces[1]);
  EXPECT_EQ(piece_at(s, 2.0), &s.pieces[2]);
}

TEST(OpenLoop, LastPieceHoldsForever) {
  const Schedule s = three_pieces();
  EXPECT_EQ(piece_at(s, 2.5), &s.pieces[2]);
  EXPECT_EQ(piece_at(s, 1e9), &s.pieces[2]);
  EXPECT_EQ(piece_at(s, std::numeric_limits<double>::infinity()), &s.pieces[2]);
  EXPECT_EQ(piece_at(s, 1e9)->forces(0), 2.0);
}

TEST(OpenLoop, SinglePieceAtTimeZero) {
  Schedule s;
  s.pieces.push_back(SchedulePiece{});  // start = 0, thrusters off
  EXPECT_EQ(piece_at(s, -1e-12), nullptr);
  EXPECT_EQ(piece_at(s, 0.0), &s.pieces[0]);
  EXPECT_EQ(piece_at(s, 100.0), &s.pieces[0]);
}

}  // namespace
}  // namespace snookie::control
