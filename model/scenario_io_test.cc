#include <gtest/gtest.h>
#include "model/test_util.h"

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "model/error.h"
#include "model/random.h"
#include "model/scenario.h"
#include "model/utility.h"

namespace dta {
namespace {

using C = Capability;

using testing_util::error_of;

std::string parse_error(std::string_view text, Area area = {}) {
  return error_of([&] { parse_scenario(text, "s.txt", area); });
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kRarityExample =
    "1.0: UAV<0> enters at pt<200.0, 200.0> heading<0.0> with speed<1.0>\n"
    "  and capability<BOMB,MISSILE> and rank<0>.\n"
    "2.0: T<0> appears at pt<100.0, 100.0> with priority<1> requiring capability<BOMB>.\n"
    "2.0: T<1> appears at pt<300.0, 300.0> with priority<1> requiring capability<MISSILE>.\n";

// ---- parsing ----

TEST(ScenarioParse, TheStudysRarityExample) {
  Scenario s = parse_scenario(kRarityExample, "rarity.txt");
  ASSERT_EQ(1u, s.robots().size());
  ASSERT_EQ(2u, s.tasks().size());
  ASSERT_EQ(3u, s.events().size());
  const Robot& r = s.robot(RobotId{0});
  EXPECT_EQ((Vec2{200.0, 200.0}), r.position);
  EXPECT_EQ(0.0, r.heading);
  EXPECT_EQ(1.0, r.speed);
  EXPECT_EQ((CapabilitySet{C::Bomb, C::Missile}), r.capabilities);
  EXPECT_EQ(0, r.rank);
  EXPECT_EQ(1.0, r.enter_time);
  const Task& t1 = s.task(TaskId{1});
  EXPECT_EQ((Vec2{300.0, 300.0}), t1.position);
  EXPECT_EQ(1, t1.priority);
  EXPECT_EQ(CapabilitySet{C::Missile}, t1.required);
  EXPECT_EQ(2.0, t1.appear_time);
  EXPECT_EQ((Event{1.0, RobotEnters{RobotId{0}}}), s.events()[0]);
  EXPECT_EQ((Event{2.0, TaskAppears{TaskId{0}}}), s.events()[1]);
  EXPECT_EQ((Event{2.0, TaskAppears{TaskId{1}}}), s.events()[2]);
  EXPECT_EQ(Area{}, s.area());
}

TEST(ScenarioParse, AllFiveCommandsAndTheirCanonicalText) {
  const std::string text =
      "0: UAV<0> enters at pt<10, 20> heading<90> with speed<2.5> and capability<EO, IR> and "
      "rank<3>.\n"
      "0.5: UAV<1> enters at pt<0, 600> heading<359.5> with capability<B> and rank<0>.\n"
      "1: T<0> appears at pt<800, 0> with priority<5> requiring capability<SAR_RADAR>.\n"
      "2: UAV<1> generates T<1> at pt<1.25, 2.5> with priority<2> requiring "
      "capability<BOMB,MISSILE>.\n"
      "3: T<2> transmitted to UAV<0> from user pt<7, 8> with priority<1> requiring "
      "capability<INFRA_RED>.\n"
      "4: UAV<0> fails.\n";
  Scenario s = parse_scenario(text, "five.txt");
  ASSERT_EQ(6u, s.events().size());
  EXPECT_EQ((Event{2.0, TaskGenerated{RobotId{1}, TaskId{1}}}), s.events()[3]);
  EXPECT_EQ((Event{3.0, TaskTransmitted{TaskId{2}, RobotId{0}}}), s.events()[4]);
  EXPECT_EQ((Event{4.0, RobotFails{RobotId{0}}}), s.events()[5]);
  EXPECT_FALSE(s.robot(RobotId{1}).speed.has_value());
  EXPECT_EQ((Vec2{7, 8}), s.task(TaskId{2}).position);  // the user pt is the task's position
  EXPECT_EQ(3.0, s.task(TaskId{2}).appear_time);
  EXPECT_EQ(
      "0.0: UAV<0> enters at pt<10.0, 20.0> heading<90.0> with speed<2.5> and "
      "capability<ELECTRO_OPTICAL,INFRA_RED> "
      "and rank<3>.\n"
      "0.5: UAV<1> enters at pt<0.0, 600.0> heading<359.5> with capability<BOMB> and rank<0>.\n"
      "1.0: T<0> appears at pt<800.0, 0.0> with priority<5> requiring capability<SAR_RADAR>.\n"
      "2.0: UAV<1> generates T<1> at pt<1.25, 2.5> with priority<2> requiring "
      "capability<BOMB,MISSILE>.\n"
      "3.0: T<2> transmitted to UAV<0> from user pt<7.0, 8.0> with priority<1> requiring "
      "capability<INFRA_RED>.\n"
      "4.0: UAV<0> fails.\n",
      write_scenario(s));
  EXPECT_EQ(s, parse_scenario(write_scenario(s), "again"));
}

// ---- ids: distinct, in any order, with gaps (docs/model.md#entities) ----

// in canonical form, so that writing the parsed scenario gives this text back
const std::string kSparseIds =
    "1.0: UAV<1> enters at pt<10.0, 10.0> heading<0.0> with capability<BOMB> and rank<0>.\n"
    "1.0: UAV<0> enters at pt<20.0, 20.0> heading<0.0> with capability<BOMB> and rank<0>.\n"
    "2.0: T<7> appears at pt<30.0, 30.0> with priority<1> requiring capability<BOMB>.\n"
    "2.0: UAV<0> generates T<3> at pt<40.0, 40.0> with priority<2> requiring capability<BOMB>.\n"
    "3.0: T<12> transmitted to UAV<1> from user pt<50.0, 50.0> with priority<3> requiring capability<BOMB>.\n"
    "4.0: UAV<1> fails.\n"
    "5.0: UAV<40> enters at pt<60.0, 60.0> heading<0.0> with capability<BOMB> and rank<0>.\n"
    "5.0: T<0> appears at pt<70.0, 70.0> with priority<4> requiring capability<BOMB>.\n";

TEST(ScenarioIds, AnyDistinctIdsInAnyOrderAreAccepted) {
  const Scenario s = parse_scenario(kSparseIds, "sparse.txt");
  // indexed by ascending id, whatever the file order
  ASSERT_EQ(3u, s.robots().size());
  ASSERT_EQ(4u, s.tasks().size());
  std::vector<std::int64_t> robot_ids, task_ids;
  for (const Robot& r : s.robots()) robot_ids.push_back(r.label);
  for (const Task& t : s.tasks()) task_ids.push_back(t.label);
  EXPECT_EQ((std::vector<std::int64_t>{0, 1, 40}), robot_ids);
  EXPECT_EQ((std::vector<std::int64_t>{0, 3, 7, 12}), task_ids);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(RobotId{static_cast<std::int32_t>(k)}, s.robots()[k].id);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(TaskId{static_cast<std::int32_t>(k)}, s.tasks()[k].id);
  // each keeps what its own command said
  EXPECT_EQ((Vec2{20, 20}), s.robot(RobotId{0}).position);  // UAV<0>
  EXPECT_EQ((Vec2{10, 10}), s.robot(RobotId{1}).position);  // UAV<1>
  EXPECT_EQ((Vec2{60, 60}), s.robot(RobotId{2}).position);  // UAV<40>
  EXPECT_EQ(5.0, s.robot(RobotId{2}).enter_time);
  EXPECT_EQ((Vec2{70, 70}), s.task(TaskId{0}).position);  // T<0>, introduced last
  EXPECT_EQ(5.0, s.task(TaskId{0}).appear_time);
  EXPECT_EQ(2, s.task(TaskId{1}).priority);  // T<3>
  EXPECT_EQ((Vec2{50, 50}), s.task(TaskId{3}).position);  // T<12>
  // the commands in file order, naming robots and tasks by index
  const std::vector<Event> events = {{1.0, RobotEnters{RobotId{1}}},
                                     {1.0, RobotEnters{RobotId{0}}},
                                     {2.0, TaskAppears{TaskId{2}}},
                                     {2.0, TaskGenerated{RobotId{0}, TaskId{1}}},
                                     {3.0, TaskTransmitted{TaskId{3}, RobotId{1}}},
                                     {4.0, RobotFails{RobotId{1}}},
                                     {5.0, RobotEnters{RobotId{2}}},
                                     {5.0, TaskAppears{TaskId{0}}}};
  EXPECT_EQ(events, s.events());
  // looking ids up
  EXPECT_EQ(RobotId{2}, s.find_robot(40));
  EXPECT_EQ(RobotId{0}, s.find_robot(0));
  EXPECT_EQ(std::nullopt, s.find_robot(2));
  EXPECT_EQ(std::nullopt, s.find_robot(41));
  EXPECT_EQ(TaskId{2}, s.find_task(7));
  EXPECT_EQ(std::nullopt, s.find_task(1));
  EXPECT_EQ("UAV<40>", robot_name(s.robot(RobotId{2})));
  EXPECT_EQ("T<12>", task_name(s.task(TaskId{3})));
  // written back in file order under the file's ids
  EXPECT_EQ(kSparseIds, write_scenario(s));
  EXPECT_EQ(s, parse_scenario(write_scenario(s), "again"));
}

TEST(ScenarioIds, TheCasesOnceRejectedAsOutOfOrder) {
  const std::string robot = " enters at pt<200.0, 200.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.\n";
  const std::string task = " appears at pt<100.0, 100.0> with priority<1> requiring capability<BOMB>.\n";
  // the first robot is UAV<1>
  EXPECT_EQ("", parse_error("1.0: UAV<1>" + robot));
  EXPECT_EQ(1, parse_scenario("1.0: UAV<1>" + robot, "a").robot(RobotId{0}).label);
  // UAV<1> then UAV<0>: UAV<0> acts first
  const Scenario two = parse_scenario("1.0: UAV<1>" + robot + "2.0: UAV<0>" + robot, "b");
  EXPECT_EQ(0, two.robot(RobotId{0}).label);
  EXPECT_EQ(2.0, two.robot(RobotId{0}).enter_time);
  // the first task is T<7>; T<2> after T<0>; a generated task that skips ids
  EXPECT_EQ("", parse_error("1.0: UAV<0>" + robot + "2.0: T<7>" + task));
  EXPECT_EQ("", parse_error("1.0: UAV<0>" + robot + "2.0: T<0>" + task + "2.0: T<2>" + task));
  EXPECT_EQ("", parse_error("1.0: UAV<0>" + robot + "2.0: T<0>" + task +
                            "3.0: UAV<0> generates T<5> at pt<10,10> with priority<2> requiring capability<BOMB>.\n"));
  // the largest id; a robot and a task may share an id
  EXPECT_EQ("", parse_error("1.0: UAV<2147483647>" + robot + "2.0: T<2147483647>" + task));
}

TEST(ScenarioIds, ErrorsNameTheFilesIdsAndPlaces) {
  const std::string robot = " enters at pt<1, 1> heading<0> with capability<BOMB> and rank<0>.\n";
  const std::string task = " appears at pt<1, 1> with priority<1> requiring capability<BOMB>.\n";
  EXPECT_EQ("s.txt:3:10: duplicate robot id UAV<9>: it entered at line 1",
            parse_error("1: UAV<9>" + robot + "1: UAV<2>" + robot + "2.0: UAV<9>" + robot));
  EXPECT_EQ("s.txt:3:8: duplicate task id T<30>: it was introduced at line 1",
            parse_error("1: T<30>" + task + "1: T<4>" + task + "2.0: T<30>" + task));
  EXPECT_EQ("s.txt:3:6: duplicate task id T<30>: it was introduced at line 1",
            parse_error("1: T<30>" + task + "1: UAV<6>" + robot +
                        "2: T<30> transmitted to UAV<6> from user pt<1,1> with priority<1> requiring capability<BOMB>.\n"));
  EXPECT_EQ("s.txt:2:8: UAV<3> fails before it enters", parse_error("1: UAV<7>" + robot + "2: UAV<3> fails.\n"));
  EXPECT_EQ("s.txt:2:6: T id '2147483648' is too large (ids are at most 2147483647)",
            parse_error("1: UAV<7>" + robot + "2: T<2147483648>" + task));
  EXPECT_EQ("s.txt:1:8: UAV id '99999999999999999999' is too large", parse_error("1: UAV<99999999999999999999>" + robot));
}

TEST(ScenarioIds, RelabelKeepingTheOrderKeepsEveryIndex) {
  const Scenario s = parse_scenario(kSparseIds, "sparse.txt");
  const auto f = [](std::int64_t n) { return 3 * n + 5; };
  const Scenario r = relabel(s, f, f);
  // the same indices, commands and values; only the ids differ
  EXPECT_EQ(s.events(), r.events());
  ASSERT_EQ(s.robots().size(), r.robots().size());
  for (std::size_t k = 0; k < s.robots().size(); ++k) {
    Robot expected = s.robots()[k];
    expected.label = f(expected.label);
    EXPECT_EQ(expected, r.robots()[k]);
  }
  ASSERT_EQ(s.tasks().size(), r.tasks().size());
  for (std::size_t k = 0; k < s.tasks().size(); ++k) {
    Task expected = s.tasks()[k];
    expected.label = f(expected.label);
    EXPECT_EQ(expected, r.tasks()[k]);
  }
  // its text is the original's with every id renamed
  std::string renamed;
  const std::regex id(R"((UAV|T)<(\d+)>)");
  std::string text = write_scenario(s);
  std::sregex_iterator it(text.begin(), text.end(), id), end;
  std::size_t last = 0;
  for (; it != end; ++it) {
    renamed += text.substr(last, static_cast<std::size_t>(it->position()) - last);
    renamed += (*it)[1].str() + "<" + std::to_string(f(std::stoll((*it)[2].str()))) + ">";
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  renamed += text.substr(last);
  EXPECT_EQ(renamed, write_scenario(r));
  EXPECT_NE(text, renamed);
  // and it reads back as it is
  EXPECT_EQ(r, parse_scenario(write_scenario(r), "r.txt"));
}

TEST(ScenarioIds, RelabelChangingTheOrderReindexes) {
  const Scenario s = parse_scenario(kSparseIds, "sparse.txt");
  // robots 0, 1, 40 -> 100, 99, 60; tasks 0, 3, 7, 12 -> 12, 9, 5, 0
  const Scenario r = relabel(s, [](std::int64_t n) { return 100 - n; }, [](std::int64_t n) { return 12 - n; });
  std::vector<std::int64_t> robot_ids, task_ids;
  for (const Robot& x : r.robots()) robot_ids.push_back(x.label);
  for (const Task& x : r.tasks()) task_ids.push_back(x.label);
  EXPECT_EQ((std::vector<std::int64_t>{60, 99, 100}), robot_ids);
  EXPECT_EQ((std::vector<std::int64_t>{0, 5, 9, 12}), task_ids);
  // each command still names the same robot and task, under the new ids
  ASSERT_EQ(s.events().size(), r.events().size());
  for (std::size_t e = 0; e < s.events().size(); ++e) {
    EXPECT_EQ(s.events()[e].time, r.events()[e].time);
    ASSERT_EQ(s.events()[e].body.index(), r.events()[e].body.index());
  }
  const auto& gen = std::get<TaskGenerated>(r.events()[3].body);
  EXPECT_EQ(100, r.robot(gen.by).label);   // was UAV<0>
  EXPECT_EQ(9, r.task(gen.task).label);    // was T<3>
  EXPECT_EQ((Vec2{40, 40}), r.task(gen.task).position);
  const auto& sent = std::get<TaskTransmitted>(r.events()[4].body);
  EXPECT_EQ(99, r.robot(sent.to).label);  // was UAV<1>
  EXPECT_EQ(0, r.task(sent.task).label);  // was T<12>
  EXPECT_EQ(r, parse_scenario(write_scenario(r), "r.txt"));
  // relabelling back gives the original
  EXPECT_EQ(s, relabel(r, [](std::int64_t n) { return 100 - n; }, [](std::int64_t n) { return 12 - n; }));
  // a map that merges two ids, or leaves the range, is an error
  EXPECT_EQ("robot id UAV<5> is used twice",
            error_of([&] { relabel(s, [](std::int64_t n) { return n == 40 ? 1 : 5; }, [](std::int64_t n) { return n; }); }));
  EXPECT_EQ("task id T<0> is used twice",
            error_of([&] { relabel(s, [](std::int64_t n) { return n; }, [](std::int64_t n) { return n / 8; }); }));
  EXPECT_EQ("robot UAV<-1>: id -1 is outside [0, 2147483647]",
            error_of([&] { relabel(s, [](std::int64_t n) { return n - 1; }, [](std::int64_t n) { return n; }); }));
  EXPECT_EQ("task T<2147483648>: id 2147483648 is outside [0, 2147483647]",
            error_of([&] { relabel(s, [](std::int64_t n) { return n; }, [](std::int64_t n) { return n + kMaxScenarioId - 11; }); }));
}

TEST(ScenarioParse, WrappingCommentsBlankLinesAndFlexibleSpaces) {
  const std::string text =
      "\xEF\xBB\xBF# a byte-order mark, then a comment\r\n"
      "\r\n"
      "   # an indented comment\n"
      "1.0 :UAV < 0 > enters\n"
      "  at pt< 200.0 ,200.0 >\n"
      "# a comment line inside a wrapped command\n"
      "\theading<0.0>   with speed< 1.0 > and\n"
      "  capability< BOMB , MISSILE >\n"
      "  and rank<0>  .   # a comment after the command\r\n"
      "2.0: T<0> appears at pt<100.0, 100.0> with priority<1> requiring capability<B>.\n"
      "\n\n"
      "2.0: T<1> appears at pt<300.0,300.0> with priority< 1 > requiring capability<M>."  // no
                                                                                          // final
                                                                                          // newline
      ;
  EXPECT_EQ(parse_scenario(kRarityExample, "a"), parse_scenario(text, "b"));
}

TEST(ScenarioParse, SpeedMayBeOmittedInEitherSpelling) {
  Scenario a = parse_scenario(
      "1: UAV<0> enters at pt<1,1> heading<0> with capability<EO> and rank<0>.\n", "a");
  Scenario b = parse_scenario(
      "1: UAV<0> enters at pt<1,1> heading<0> and capability<EO> and rank<0>.\n", "b");
  Scenario c =
      parse_scenario("1: UAV<0> enters at pt<1,1> heading<0> capability<EO> and rank<0>.\n", "c");
  EXPECT_FALSE(a.robot(RobotId{0}).speed.has_value());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_EQ(
      "1.0: UAV<0> enters at pt<1.0, 1.0> heading<0.0> with capability<ELECTRO_OPTICAL> and "
      "rank<0>.\n",
      write_scenario(a));
}

TEST(ScenarioParse, AreaCommandSetsTheFilesArea) {
  const std::string text =
      "area<2000, 1500.5>.\n"
      "1: UAV<0> enters at pt<1999,1500> heading<0> with speed<1> and capability<EO> and "
      "rank<0>.\n";
  Scenario s = parse_scenario(text, "big.txt");
  EXPECT_EQ((Area{2000, 1500.5}), s.area());
  EXPECT_EQ("area<2000.0, 1500.5>.\n", write_scenario(s).substr(0, 22));
  EXPECT_EQ(s, parse_scenario(write_scenario(s), "again"));
  // the writer omits the area when it is the default it is given
  EXPECT_EQ(std::string::npos, write_scenario(s, Area{2000, 1500.5}).find("area<"));
  EXPECT_EQ(s, parse_scenario(write_scenario(s, Area{2000, 1500.5}), "again", Area{2000, 1500.5}));
  // without the command the configured area applies
  const std::string plain = text.substr(text.find('\n') + 1);
  EXPECT_EQ((Area{3000, 3000}), parse_scenario(plain, "p", Area{3000, 3000}).area());
  EXPECT_EQ(
      "p:1:24: x coordinate '1999' is outside the area: x must be in [0, 800] (the configured "
      "area; a file "
      "may set its own with a first command area<w,h>.)",
      error_of([&] { parse_scenario(plain, "p"); }));
}

TEST(ScenarioParse, NumberFormsAndBoundaries) {
  Scenario s = parse_scenario(
      "1e0: UAV<0> enters at pt<8e2, 0.6e3> heading<+359.999> with speed<.5> and capability<EO> "
      "and rank<+7>.\n"
      "1: T<0> appears at pt<0, 0> with priority<1> requiring capability<C>.\n",
      "n");
  EXPECT_EQ((Vec2{800, 600}), s.robot(RobotId{0}).position);
  EXPECT_EQ(359.999, s.robot(RobotId{0}).heading);
  EXPECT_EQ(0.5, s.robot(RobotId{0}).speed);
  EXPECT_EQ(7, s.robot(RobotId{0}).rank);
  EXPECT_EQ(1.0, s.task(TaskId{0}).appear_time);
}

TEST(ScenarioParse, ErrorsCarryFileLineAndColumn) {
  EXPECT_EQ(
      "s.txt:2:5: expected ':' after the time, found 'T'",
      parse_error("1: UAV<0> enters at pt<1,1> heading<0> with capability<EO> and rank<0>.\n"
                  "2.0 T<0> appears at pt<1,1> with priority<1> requiring capability<EO>.\n"));
  EXPECT_EQ(
      "s.txt:2:4: y coordinate 'x' is not a number",
      parse_error("1: T<0> appears at pt<1,\n   x> with priority<1> requiring capability<EO>.\n"));
  EXPECT_EQ(
      "s.txt:1:28: expected '>' after the y coordinate, found ','",
      parse_error("1: T<0> appears at pt<1, 2 , 3> with priority<1> requiring capability<EO>.\n"));
}

TEST(ScenarioParse, MissingFileIsAnError) {
  EXPECT_EQ(0u, error_of([] {
                  read_scenario_file("/nonexistent/x.txt");
                }).rfind("/nonexistent/x.txt: cannot open file", 0));
}

// ---- the malformed corpus: every file gives its expected error ----

TEST(ScenarioCorpus, EveryMalformedFileGivesItsExpectedError) {
  const std::filesystem::path dir =
      std::filesystem::path(DTA_TESTS_DIR) / "scenarios" / "malformed";
  const std::regex located(R"(^\d+:\d+: )");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    ++files;
    std::filesystem::path expected_path = entry.path();
    expected_path.replace_extension(".expected");
    ASSERT_TRUE(std::filesystem::exists(expected_path)) << "no sidecar for " << entry.path();
    std::string expected = slurp(expected_path);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
      expected.pop_back();
    const std::string path = entry.path().string();
    std::string message;
    try {
      Scenario s = read_scenario_file(path);
      ADD_FAILURE() << path << " was accepted:\n" << write_scenario(s);
      continue;
    } catch (const Error& e) {
      message = e.what();
    }
    if (std::regex_search(expected, located)) {
      // the exact `line:column: message`
      EXPECT_EQ(path + ":" + expected, message);
    } else {
      EXPECT_NE(std::string::npos, message.find(expected)) << message;
    }
  }
  EXPECT_GE(files, 40);
}

// ---- 50 MB lines: linear time, no crash, exact positions ----

class HugeLine : public ::testing::Test {
 protected:
  static constexpr std::size_t kSize = 50u * 1024 * 1024;
  const std::string robot_ =
      "1: UAV<0> enters at pt<1,1> heading<0> with speed<1> and capability<EO> and rank<0>.\n";
};

TEST_F(HugeLine, CommentLineIsSkipped) {
  std::string text = "#" + std::string(kSize, 'x') + "\n" + robot_;
  EXPECT_EQ(1u, parse_scenario(text, "c").robots().size());
}

TEST_F(HugeLine, SpacesInsideACommandAreAllowed) {
  std::string text = "1: UAV<0> enters at pt<1," + std::string(kSize, ' ') +
                     "1> heading<0> with speed<1> and capability<EO> and rank<0>.\n";
  EXPECT_EQ((Vec2{1, 1}), parse_scenario(text, "s").robot(RobotId{0}).position);
  // an error after the spaces reports the right column
  text.replace(text.find("heading"), 7, "heeding");
  EXPECT_EQ("s.txt:1:" + std::to_string(text.find("heeding") + 1) +
                ": expected 'heading' after the position, found 'heeding'",
            parse_error(text));
  EXPECT_EQ(25 + kSize + 3, text.find("heeding"));
}

TEST_F(HugeLine, HugeNumberIsRejectedAsTooLong) {
  std::string text = robot_ + "2: T<0> appears at pt<" + std::string(kSize, '7') +
                     ", 1> with priority<1> requiring capability<EO>.\n";
  EXPECT_EQ("s.txt:2:23: x coordinate is too long (" + std::to_string(kSize) +
                " characters; at most 400)",
            parse_error(text));
}

TEST_F(HugeLine, GarbageWordIsReportedBriefly) {
  std::string msg = parse_error(robot_ + std::string(kSize, 'q') + "\n");
  EXPECT_EQ(
      "s.txt:2:1: expected a command starting with its time (e.g. `1.0: UAV<0> enters ...`), found "
      "'qqqqqqqqqqqqqqqqqqqqqqqq...'",
      msg);
}

TEST_F(HugeLine, BinaryBytesAreReportedByValue) {
  EXPECT_EQ(
      "s.txt:2:1: expected a command starting with its time (e.g. `1.0: UAV<0> enters ...`), found "
      "byte 0xff",
      parse_error(robot_ + std::string(kSize, '\xff')));
  EXPECT_EQ(
      "s.txt:2:1: expected a command starting with its time (e.g. `1.0: UAV<0> enters ...`), found "
      "byte 0x00",
      parse_error(robot_ + std::string(kSize, '\0')));
}

TEST_F(HugeLine, HugeCapabilityNameIsCutInTheMessage) {
  const std::string head = "1: UAV<0> enters at pt<1,1> heading<0> with capability<";
  std::string msg = parse_error(head + std::string(kSize, 'Z') + "> and rank<0>.\n");
  EXPECT_EQ("s.txt:1:" + std::to_string(head.size() + 1) +
                ": unknown capability 'ZZZZZZZZZZZZZZZZZZZZZZZZ...'",
            msg.substr(0, msg.find(" (expected")));
}

TEST_F(HugeLine, UnterminatedHugeCommandIsATruncation) {
  std::string msg = parse_error("1: UAV<0> enters at pt<1,1>" + std::string(kSize, ' '));
  EXPECT_EQ("s.txt:1:" + std::to_string(28 + kSize) +
                ": unexpected end of file in the command that starts at line 1 (truncated?): "
                "expected 'heading' after "
                "the position",
            msg);
}

// ---- the shipped verification scenarios (docs/model.md#verification-scenarios) ----

// Each file is valid, and under the default utility each robot's first choice from where it
// enters is the task its header names (the simulator's `dta verify` checks the whole run).
TEST(VerificationFiles, ParseAndFirstChoicesMatchTheirHeaders) {
  struct Case {
    const char* name;
    int robot;
    int first;   // the task it takes first
    int second;  // the task it takes next, from the first one's position (-1: none)
    const char* expect_line;
  };
  const Case cases[] = {
      {"basic", 0, 0, 1, "# expect: UAV<0> completes T<0>, T<1>"},
      {"temporal", 0, 0, 1, "# expect: UAV<0> completes T<0>, T<1>"},
      {"capability", 0, 1, 0, "# expect: UAV<0> completes T<1>, T<0>"},
      {"priority", 0, 1, 0, "# expect: UAV<0> completes T<1>, T<0>"},
      {"proximity", 0, 1, 0, "# expect: UAV<0> completes T<1>, T<0>"},
      {"rarity", 0, 1, 0, "# expect: UAV<0> completes T<1>, T<0>"},
      {"duplicate_work", 0, 0, 1, "# expect: UAV<0> completes T<0>, T<1>"},
      {"duplicate_work", 1, 0, 1,
       "# expect: UAV<1> completes nothing"},  // it heads for T1 then T2 too
      {"two_robot_capability", 0, 0, -1, "# expect: UAV<0> completes T<0>"},
      {"two_robot_capability", 1, 1, -1, "# expect: UAV<1> completes T<1>"},
  };
  CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  UtilityFunction uf(UtilityParams{}, data);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = std::string(DTA_DATA_DIR) + "/verification/" + c.name + ".txt";
    const std::string text = slurp(path);
    EXPECT_NE(std::string::npos, text.find(c.expect_line));
    Scenario s = parse_scenario(text, path);
    ASSERT_EQ(2u, s.tasks().size());
    const Robot& r = s.robot(RobotId{c.robot});
    // the best task for the robot standing at `from`
    auto best_from = [&](Vec2 from, int skip) {
      int best = -1;
      double best_u = 0.0;
      for (const Task& t : s.tasks()) {
        if (t.id.value == skip) continue;
        UtilityTerms u =
            uf.evaluate(r.capabilities, t.required, t.priority, distance(from, t.position), 1500.0);
        if (u.total > 0.0 && (best < 0 || utility_better(u.total, t.id, best_u, TaskId{best}))) {
          best = t.id.value;
          best_u = u.total;
        }
      }
      return best;
    };
    EXPECT_EQ(c.first, best_from(r.position, -1));
    if (c.second >= 0) {
      EXPECT_EQ(c.second, best_from(s.task(TaskId{c.first}).position, c.first));
    }
  }
}

// ---- round trip on random scenarios ----

// a random scenario that satisfies every rule, with awkward numbers on purpose
class RandomScenarioMaker {
 public:
  explicit RandomScenarioMaker(std::uint64_t seed) : rng_(seed) {}

  Scenario make() {
    robots_.clear();
    tasks_.clear();
    events_.clear();
    state_.clear();
    area_ = rng_.bernoulli(0.7) ? Area{} : Area{awkward(1e-3, 1e6), awkward(1e-3, 1e6)};
    const int n_events = static_cast<int>(rng_.uniform_int(40));
    double t = rng_.bernoulli(0.2) ? 0.0 : awkward(0.0, 100.0);
    for (int e = 0; e < n_events; ++e) {
      // time: repeated, a small step, or a big jump
      const std::uint64_t step = rng_.uniform_int(4);
      if (step == 1) t += rng_.uniform(0.0, 10.0);
      if (step == 2) t += std::floor(rng_.uniform(0.0, 1000.0));
      if (step == 3) t = std::nextafter(t, 1e300);
      add_event(t);
    }
    if (events_.empty()) add_robot(t);
    // dense ids in file order, or distinct ones in any order with gaps (up to the largest)
    if (rng_.bernoulli(0.5)) {
      for (Robot& r : robots_) r.label = r.id.value;
      for (Task& k : tasks_) k.label = k.id.value;
      return Scenario(area_, robots_, tasks_, events_);
    }
    draw_ids(robots_);
    draw_ids(tasks_);
    return Scenario::from_any_order(area_, robots_, tasks_, events_);
  }

 private:
  // uniform doubles with all their digits, integers, and the interval's ends
  double awkward(double lo, double hi) {
    switch (rng_.uniform_int(6)) {
      case 0:
        return lo;
      case 1:
        return hi;
      case 2:
        return std::floor(rng_.uniform(lo, hi));
      case 3:
        return std::min(hi, lo + rng_.uniform01() * 1e-9);
      default:
        return rng_.uniform(lo, hi);
    }
  }
  Vec2 point() { return {awkward(0.0, area_.width), awkward(0.0, area_.height)}; }
  // distinct random ids: small ones (so reversals and near-collisions happen), large ones, the largest
  template <typename Item>
  void draw_ids(std::vector<Item>& items) {
    std::set<std::int64_t> used;
    for (Item& item : items) {
      std::int64_t id = 0;
      do {
        const std::uint64_t kind = rng_.uniform_int(10);
        id = kind == 0 ? kMaxScenarioId
                       : static_cast<std::int64_t>(rng_.uniform_int(kind < 8 ? 3 * items.size() + 1 : 2147483648u));
      } while (!used.insert(id).second);
      item.label = id;
    }
  }
  CapabilitySet caps() {
    CapabilitySet s;
    while (s.empty())
      s = CapabilitySet::from_bits(static_cast<std::uint8_t>(rng_.uniform_int(128)));
    return s;
  }
  Task task(double t) {
    Task k;
    k.id = TaskId{static_cast<std::int32_t>(tasks_.size())};
    k.position = point();
    k.priority = 1 + static_cast<int>(rng_.uniform_int(5));
    k.required = caps();
    k.appear_time = t;
    return k;
  }
  void add_robot(double t) {
    Robot r;
    r.id = RobotId{static_cast<std::int32_t>(robots_.size())};
    r.position = point();
    r.heading = std::min(awkward(0.0, 360.0), std::nextafter(360.0, 0.0));
    if (rng_.bernoulli(0.8)) r.speed = rng_.bernoulli(0.5) ? 1.0 : std::max(kMinSpeed, awkward(kMinSpeed, 50.0));
    r.capabilities = caps();
    r.rank = static_cast<int>(rng_.uniform_int(rng_.bernoulli(0.1) ? 2147483647u : 10u));
    r.enter_time = t;
    robots_.push_back(r);
    state_.push_back(0);
    events_.push_back({t, RobotEnters{r.id}});
  }
  void add_event(double t) {
    std::vector<std::size_t> present, entered;
    for (std::size_t i = 0; i < state_.size(); ++i) {
      entered.push_back(i);
      if (state_[i] == 0) present.push_back(i);
    }
    switch (rng_.uniform_int(5)) {
      case 0:
        add_robot(t);
        return;
      case 1:
        break;
      case 2:
        if (!present.empty()) {
          auto by = static_cast<std::int32_t>(present[rng_.uniform_int(present.size())]);
          tasks_.push_back(task(t));
          events_.push_back({t, TaskGenerated{RobotId{by}, tasks_.back().id}});
          return;
        }
        break;
      case 3:
        if (!present.empty()) {
          std::size_t r = present[rng_.uniform_int(present.size())];
          state_[r] = 1;
          events_.push_back({t, RobotFails{RobotId{static_cast<std::int32_t>(r)}}});
          return;
        }
        break;
      case 4:
        if (!entered.empty()) {
          auto to = static_cast<std::int32_t>(entered[rng_.uniform_int(entered.size())]);
          tasks_.push_back(task(t));
          events_.push_back({t, TaskTransmitted{tasks_.back().id, RobotId{to}}});
          return;
        }
        break;
    }
    tasks_.push_back(task(t));
    events_.push_back({t, TaskAppears{tasks_.back().id}});
  }

  Rng rng_;
  Area area_;
  std::vector<Robot> robots_;
  std::vector<Task> tasks_;
  std::vector<Event> events_;
  std::vector<int> state_;  // 0 present, 1 failed
};

TEST(ScenarioRoundTrip, WriteThenReadGivesTheSameScenarioOnThousandsOfRandomOnes) {
  RandomScenarioMaker maker(derive_seed(20260101, {2}));
  int kinds_seen[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    Scenario s = maker.make();
    for (const Event& e : s.events()) ++kinds_seen[e.body.index()];
    const std::string text = write_scenario(s);
    Scenario back = parse_scenario(text, "round" + std::to_string(i));
    ASSERT_EQ(s, back) << text;
    // canonical: writing the parsed scenario gives the same text
    ASSERT_EQ(text, write_scenario(back));
  }
  for (int k = 0; k < 5; ++k) EXPECT_GT(kinds_seen[k], 100) << "event kind " << k;
}

// ---- mutated and truncated files: an error with a place, or a scenario that round-trips ----

// the outcome of parsing `text`: "" if it parsed (and then it must round-trip), else the
// error, which must start with `m.txt:line:column: ` inside the text
std::string check_parse_outcome(const std::string& text) {
  Scenario s;
  try {
    s = parse_scenario(text, "m.txt");
  } catch (const Error& e) {
    const std::string msg = e.what();
    static const std::regex place(R"(^m\.txt:(\d+):(\d+): .+)");
    std::smatch m;
    if (!std::regex_search(msg, m, place)) {
      ADD_FAILURE() << "no place in: " << msg;
      return msg;
    }
    const long line = std::stol(m[1].str()), column = std::stol(m[2].str());
    const long lines = static_cast<long>(std::count(text.begin(), text.end(), '\n')) + 1;
    EXPECT_GE(line, 1);
    EXPECT_LE(line, lines) << msg;
    EXPECT_GE(column, 1);
    EXPECT_LE(column, static_cast<long>(text.size()) + 1) << msg;
    return msg;
  }
  EXPECT_EQ(s, parse_scenario(write_scenario(s), "again"));
  return "";
}

const std::string kAllKinds =
    "area<1000, 900>.\n"
    "0.5: UAV<0> enters at pt<10.25, 20> heading<90> with speed<2.5> and capability<EO, IR> and "
    "rank<3>.\n"
    "1: T<0> appears at pt<800, 0> with priority<5> requiring capability<SAR_RADAR>.\n"
    "2: UAV<0> generates T<1> at pt<1.25, 2.5> with priority<2> requiring "
    "capability<BOMB,MISSILE>.\n"
    "# a comment\n"
    "3: T<2> transmitted to UAV<0> from user pt<7, 8>\n  with priority<1> requiring "
    "capability<INFRA_RED>.\n"
    "4: UAV<0> fails.\n";

TEST(ScenarioMutations, EveryPrefixOfAFileParsesOrFailsWithAPlace) {
  int accepted = 0;
  for (std::size_t n = 0; n <= kAllKinds.size(); ++n) {
    if (check_parse_outcome(kAllKinds.substr(0, n)).empty()) ++accepted;
  }
  // a prefix parses only where it ends at the end of a command (after the '.' or its line)
  EXPECT_GT(accepted, 0);
  EXPECT_LT(accepted, 30);
}

TEST(ScenarioMutations, RandomlyMutatedFilesNeverCrashOrHalfLoad) {
  const std::string base = slurp(std::string(DTA_DATA_DIR) + "/verification/duplicate_work.txt");
  const std::string inputs[] = {kAllKinds, base, kRarityExample};
  const std::string interesting = "<>.,:#- \n\t0123456789eE+TUAVxn\r";
  Rng rng(derive_seed(99, {7}));
  int errors = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = inputs[rng.uniform_int(3)];
    const int edits = 1 + static_cast<int>(rng.uniform_int(3));
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng.uniform_int(text.size());
      switch (rng.uniform_int(5)) {
        case 0:
          text.erase(at, 1 + rng.uniform_int(8));
          break;
        case 1:
          text.insert(at, 1, interesting[rng.uniform_int(interesting.size())]);
          break;
        case 2:
          text[at] = static_cast<char>(rng.uniform_int(256));
          break;
        case 3:
          text.insert(at, text.substr(rng.uniform_int(text.size()), 1 + rng.uniform_int(12)));
          break;
        case 4:
          text.resize(at);
          break;
      }
    }
    if (!check_parse_outcome(text).empty()) ++errors;
  }
  EXPECT_GT(errors, 10000);  // most mutations are caught
}

// ---- the Scenario constructor's own checks ----

class ScenarioChecks : public ::testing::Test {
 protected:
  Robot robot(int id, double t = 0.0) {
    Robot r;
    r.id = RobotId{id};
    r.label = id;
    r.position = {1, 1};
    r.capabilities = {C::ElectroOptical};
    r.enter_time = t;
    return r;
  }
  Task task(int id, double t = 0.0) {
    Task k;
    k.id = TaskId{id};
    k.label = id;
    k.position = {2, 2};
    k.required = {C::ElectroOptical};
    k.appear_time = t;
    return k;
  }
  std::string check(std::vector<Robot> robots, std::vector<Task> tasks, std::vector<Event> events,
                    Area area = {}) {
    return error_of([&] { Scenario(area, robots, tasks, events); });
  }
};

TEST_F(ScenarioChecks, AValidScenarioIsAccepted) {
  EXPECT_EQ("", check({robot(0), robot(1, 2)}, {task(0, 1)},
                      {{0, RobotEnters{RobotId{0}}},
                       {1, TaskAppears{TaskId{0}}},
                       {2, RobotEnters{RobotId{1}}}}));
  EXPECT_EQ("", check({}, {}, {}));
}

TEST_F(ScenarioChecks, IndexedInAscendingIdOrderEachIntroducedOnce) {
  // sparse ids, entering and introduced in any order
  Robot r3 = robot(0), r9 = robot(1, 1);
  r3.label = 3;
  r9.label = 9;
  Task t7 = task(0), t8 = task(1);
  t7.label = 7;
  t8.label = 8;
  EXPECT_EQ("", check({r3, r9}, {t7, t8},
                      {{0, RobotEnters{RobotId{0}}},
                       {0, TaskAppears{TaskId{1}}},
                       {0, TaskAppears{TaskId{0}}},
                       {1, RobotEnters{RobotId{1}}}}));
  // an index that is not the position, ids not ascending, an id twice, one out of range
  EXPECT_EQ("robot number 0 (UAV<1>) has index 1, expected 0 (robots are indexed in ascending id order)",
            check({robot(1)}, {}, {{0, RobotEnters{RobotId{1}}}}));
  r9.id = RobotId{0};
  r3.id = RobotId{1};
  EXPECT_EQ("robot UAV<3> is listed after UAV<9> (robots are listed in ascending id order)", check({r9, r3}, {}, {}));
  t8.label = 7;
  EXPECT_EQ("task id T<7> is used twice", check({}, {t7, t8}, {}));
  Task big = task(0);
  big.label = kMaxScenarioId + 1;
  EXPECT_EQ("task T<2147483648>: id 2147483648 is outside [0, 2147483647]", check({}, {big}, {}));
  Robot negative = robot(0);
  negative.label = -4;
  EXPECT_EQ("robot UAV<-4>: id -4 is outside [0, 2147483647]", check({negative}, {}, {}));
  // each robot enters once, each task is introduced once, and both name what exists
  EXPECT_EQ("event 1 (time 0): robot id UAV<0> enters twice",
            check({robot(0)}, {}, {{0, RobotEnters{RobotId{0}}}, {0, RobotEnters{RobotId{0}}}}));
  EXPECT_EQ("event 1 (time 0): task id T<0> is introduced twice",
            check({}, {task(0)}, {{0, TaskAppears{TaskId{0}}}, {0, TaskAppears{TaskId{0}}}}));
  Robot late = robot(1);
  late.label = 12;
  EXPECT_EQ("robot UAV<12> never enters", check({robot(0), late}, {}, {{0, RobotEnters{RobotId{0}}}}));
  EXPECT_EQ("task T<0> is never introduced", check({}, {task(0)}, {}));
  EXPECT_EQ("event 0 (time 0): robot number 3 does not exist (the scenario has 0)",
            check({}, {}, {{0, RobotFails{RobotId{3}}}}));
  EXPECT_EQ("event 0 (time 0): task number 1 does not exist (the scenario has 1)",
            check({}, {task(0)}, {{0, TaskAppears{TaskId{1}}}}));
}

TEST_F(ScenarioChecks, FromAnyOrderSortsByIdAndRenamesTheEvents) {
  // listed as a file introduces them: UAV<8> before UAV<2>, T<5> before T<1>
  Robot a = robot(0), b = robot(1);
  a.label = 8;
  a.position = {8, 8};
  b.label = 2;
  b.position = {2, 2};
  Task x = task(0), y = task(1);
  x.label = 5;
  y.label = 1;
  y.priority = 4;
  const Scenario s = Scenario::from_any_order(Area{}, {a, b}, {x, y},
                                              {{0, RobotEnters{RobotId{0}}},
                                               {0, RobotEnters{RobotId{1}}},
                                               {0, TaskAppears{TaskId{0}}},
                                               {0, TaskGenerated{RobotId{0}, TaskId{1}}}});
  EXPECT_EQ(2, s.robot(RobotId{0}).label);
  EXPECT_EQ((Vec2{2, 2}), s.robot(RobotId{0}).position);
  EXPECT_EQ(RobotId{1}, s.robot(RobotId{1}).id);
  EXPECT_EQ(1, s.task(TaskId{0}).label);
  EXPECT_EQ(4, s.task(TaskId{0}).priority);
  EXPECT_EQ((std::vector<Event>{{0, RobotEnters{RobotId{1}}},
                                {0, RobotEnters{RobotId{0}}},
                                {0, TaskAppears{TaskId{1}}},
                                {0, TaskGenerated{RobotId{1}, TaskId{0}}}}),
            s.events());
  // an id twice; an event naming a position past the lists
  b.label = 8;
  EXPECT_EQ("robot id UAV<8> is used twice", error_of([&] { Scenario::from_any_order(Area{}, {a, b}, {}, {}); }));
  EXPECT_EQ("event 0 (time 0): robot number 1 does not exist (the scenario has 1)",
            error_of([&] { Scenario::from_any_order(Area{}, {a}, {}, {{0, RobotFails{RobotId{1}}}}); }));
  EXPECT_EQ("event 0 (time 0): task number -1 does not exist (the scenario has 0)",
            error_of([&] { Scenario::from_any_order(Area{}, {}, {}, {{0, TaskAppears{TaskId{-1}}}}); }));
}

TEST_F(ScenarioChecks, TimesAndWhoMayAct) {
  EXPECT_EQ("event 1 (time 1): time goes back (the previous command is at time 2)",
            check({robot(0, 2)}, {task(0, 1)},
                  {{2, RobotEnters{RobotId{0}}}, {1, TaskAppears{TaskId{0}}}}));
  EXPECT_EQ("event 0 (time -1): time must be in [0, 1e+15]",
            check({}, {}, {{-1, RobotFails{RobotId{0}}}}));
  // past the largest time a cycle count can hold (an undefined conversion otherwise)
  EXPECT_EQ("event 0 (time 2000000000000000): time must be in [0, 1e+15]", check({}, {}, {{2e15, RobotFails{RobotId{0}}}}));
  Task late = task(0);
  late.appear_time = 1e300;
  EXPECT_EQ("task T<0>: appear time must be in [0, 1e+15]", check({}, {late}, {{1e300, TaskAppears{TaskId{0}}}}));
  EXPECT_EQ("event 0 (time 0): robot UAV<0> fails before it enters",
            check({robot(0)}, {}, {{0, RobotFails{RobotId{0}}}}));
  EXPECT_EQ("event 2 (time 0): robot UAV<0> fails twice", check({robot(0)}, {},
                                                                {{0, RobotEnters{RobotId{0}}},
                                                                 {0, RobotFails{RobotId{0}}},
                                                                 {0, RobotFails{RobotId{0}}}}));
  EXPECT_EQ("event 0 (time 0): robot UAV<0> generates a task before it enters",
            check({robot(0)}, {task(0)},
                  {{0, TaskGenerated{RobotId{0}, TaskId{0}}}, {0, RobotEnters{RobotId{0}}}}));
  EXPECT_EQ("event 2 (time 0): robot UAV<0> generates a task after it failed",
            check({robot(0)}, {task(0)},
                  {{0, RobotEnters{RobotId{0}}},
                   {0, RobotFails{RobotId{0}}},
                   {0, TaskGenerated{RobotId{0}, TaskId{0}}}}));
  EXPECT_EQ("event 0 (time 0): task transmitted to robot UAV<0> before it enters",
            check({robot(0)}, {task(0)},
                  {{0, TaskTransmitted{TaskId{0}, RobotId{0}}}, {0, RobotEnters{RobotId{0}}}}));
  // a task may be sent to a robot that has failed (the user cannot know)
  EXPECT_EQ("", check({robot(0)}, {task(0)},
                      {{0, RobotEnters{RobotId{0}}},
                       {0, RobotFails{RobotId{0}}},
                       {0, TaskTransmitted{TaskId{0}, RobotId{0}}}}));
  EXPECT_EQ("event 0 (time 1): robot UAV<0> has enter time 0 but its command is at time 1",
            check({robot(0)}, {}, {{1, RobotEnters{RobotId{0}}}}));
}

TEST_F(ScenarioChecks, ValuesInRange) {
  const std::vector<Event> one_robot = {{0, RobotEnters{RobotId{0}}}};
  Robot r = robot(0);
  r.position = {801, 1};
  EXPECT_EQ("robot UAV<0>: position (801, 1) is outside the area [0, 800] x [0, 600]",
            check({r}, {}, one_robot));
  r = robot(0);
  r.position = {NAN, 1};
  EXPECT_EQ("robot UAV<0>: position is not finite", check({r}, {}, one_robot));
  r = robot(0);
  r.heading = 360;
  EXPECT_EQ("robot UAV<0>: heading 360 is outside [0, 360)", check({r}, {}, one_robot));
  r = robot(0);
  r.speed = 0.0;
  EXPECT_EQ("robot UAV<0>: speed 0 is outside [1e-06, 1e+09]", check({r}, {}, one_robot));
  r.speed = 1e-300;
  EXPECT_EQ("robot UAV<0>: speed 1e-300 is outside [1e-06, 1e+09]", check({r}, {}, one_robot));
  r = robot(0);
  r.rank = -1;
  EXPECT_EQ("robot UAV<0>: rank -1 is negative", check({r}, {}, one_robot));
  r = robot(0);
  r.capabilities = {};
  EXPECT_EQ("robot UAV<0>: needs at least one capability", check({r}, {}, one_robot));
  const std::vector<Event> one_task = {{0, TaskAppears{TaskId{0}}}};
  Task t = task(0);
  t.priority = 6;
  EXPECT_EQ("task T<0>: priority 6 is outside 1..5", check({}, {t}, one_task));
  t = task(0);
  t.required = {};
  EXPECT_EQ("task T<0>: requires at least one capability", check({}, {t}, one_task));
  t = task(0);
  t.position = {2, 50};
  EXPECT_EQ("task T<0>: position (2, 50) is outside the area [0, 10] x [0, 10]",
            check({}, {t}, one_task, Area{10, 10}));
  EXPECT_EQ("scenario area 0 x 10 must have a width and height in [0.001, 1e+09]", check({}, {}, {}, Area{0, 10}));
  // squared distances would underflow, or distances overflow the oracle's weights
  EXPECT_EQ("scenario area 9.9999999999999998e-201 x 1 must have a width and height in [0.001, 1e+09]",
            check({}, {}, {}, Area{1e-200, 1}));
  EXPECT_EQ("scenario area 800 x 1e+308 must have a width and height in [0.001, 1e+09]",
            check({}, {}, {}, Area{800, 1e308}));
  EXPECT_EQ("", check({}, {}, {}, Area{1e-3, 1e9}));
}


TEST(ScenarioNotes, CommandsPastTheHorizonAndTasksSentToFailedRobots) {
  const Scenario s = parse_scenario(
      "1.0: UAV<0> enters at pt<200, 200> heading<0> with speed<1> and capability<BOMB> and rank<0>.\n"
      "2.0: T<0> transmitted to UAV<0> from user pt<10,10> with priority<2> requiring capability<BOMB>.\n"
      "3.0: UAV<0> fails.\n"
      "4.0: T<1> transmitted to UAV<0> from user pt<10,10> with priority<2> requiring capability<BOMB>.\n"
      "9999.5: T<2> appears at pt<1, 1> with priority<1> requiring capability<BOMB>.\n"
      "20000: T<3> appears at pt<1, 1> with priority<1> requiring capability<BOMB>.\n",
      "n.txt");
  // T<0> reached the robot before it failed; T<1> did not. 9999.5 runs in cycle 10000, past a
  // horizon of 10000 cycles (0..9999), as does 20000
  EXPECT_EQ((std::vector<std::string>{
                "T<1> is transmitted to UAV<0> at time 4, after it failed: no robot hears of it",
                "2 commands are at or past the horizon of 10000 cycles (the first at time 9999.5) and never run (set "
                "AppMaxCycles or --max-cycles to include them)"}),
            scenario_notes(s, 10000));
  // a longer horizon runs them
  EXPECT_EQ(1u, scenario_notes(s, 20001).size());
}

}  // namespace
}  // namespace dta
