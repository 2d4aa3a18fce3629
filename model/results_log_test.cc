#include "model/results_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "model/error.h"
#include "model/file_io.h"

namespace dta {
namespace {

namespace fs = std::filesystem;

struct TempFile {
  fs::path path;
  TempFile() {
    static int n = 0;
    path = fs::temp_directory_path() / ("dta-results-log-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::remove(path);
  }
  ~TempFile() { fs::remove(path); }
};

std::string slurp(const fs::path& p) { return dta::read_file_text(p.string()); }
void spit(const fs::path& p, const std::string& text) { dta::write_file_atomically(p.string(), text, false); }

std::string mismatch(std::string_view first) { return "another log: " + std::string(first); }

// opens the log keeping every row once (a repeated row is a duplicate), returns the rows kept
std::vector<std::string> open_keyed(const fs::path& p, ResultsLog::BadLine bad, std::size_t* dropped = nullptr) {
  std::vector<std::string> rows;
  std::set<std::string> seen;
  ResultsLog log(p.string(), "#header", bad,
                 [&](std::string_view row, int) {
                   if (!seen.insert(std::string(row)).second) return false;
                   rows.emplace_back(row);
                   return true;
                 },
                 mismatch);
  if (dropped) *dropped = log.dropped();
  return rows;
}

TEST(ResultsLog, CreatesTheHeaderAndAppendsChecksummedLines) {
  TempFile f;
  {
    ResultsLog log(f.path.string(), "#header", ResultsLog::BadLine::Drop, [](std::string_view, int) { return true; },
                   mismatch);
    EXPECT_FALSE(log.existed());
    log.append("a,1");
    log.append("b,2");
    log.close();
  }
  EXPECT_EQ("#header\n" + ResultsLog::line("a,1") + ResultsLog::line("b,2"), slurp(f.path));
  EXPECT_EQ("a,1,", ResultsLog::line("a,1").substr(0, 4));
  EXPECT_EQ(4u + 16u + 1u, ResultsLog::line("a,1").size());
  EXPECT_EQ((std::vector<std::string>{"a,1", "b,2"}), open_keyed(f.path, ResultsLog::BadLine::Drop));
}

TEST(ResultsLog, RepairsATornTailToWholeLines) {
  TempFile f;
  const std::string whole = "#header\n" + ResultsLog::line("a,1") + ResultsLog::line("b,2");
  const std::string third = ResultsLog::line("c,3");
  // cut anywhere in the last line: the file goes back to the whole lines before it
  for (std::size_t cut = 1; cut < third.size(); ++cut) {
    spit(f.path, whole + third.substr(0, cut));
    std::size_t dropped = 0;
    EXPECT_EQ((std::vector<std::string>{"a,1", "b,2"}), open_keyed(f.path, ResultsLog::BadLine::Drop, &dropped));
    EXPECT_EQ(1u, dropped);
    EXPECT_EQ(whole, slurp(f.path)) << "cut " << cut;
  }
  // a torn header: nothing was finished
  spit(f.path, "#hea");
  EXPECT_TRUE(open_keyed(f.path, ResultsLog::BadLine::Drop).empty());
  EXPECT_EQ("#header\n", slurp(f.path));
  // appending after a repair continues on a whole line
  spit(f.path, whole + third.substr(0, 5));
  {
    ResultsLog log(f.path.string(), "#header", ResultsLog::BadLine::Drop, [](std::string_view, int) { return true; },
                   mismatch);
    log.append("c,3");
  }
  EXPECT_EQ(whole + third, slurp(f.path));
}

TEST(ResultsLog, DropsDuplicatesAndCorruptLinesOrCutsThere) {
  TempFile f;
  const std::string a = ResultsLog::line("a,1"), b = ResultsLog::line("b,2"), c = ResultsLog::line("c,3");
  std::string corrupt = b;
  corrupt[0] = 'x';  // the checksum no longer matches
  // Drop: only the duplicate and the corrupt line go
  spit(f.path, "#header\n" + a + a + corrupt + c);
  std::size_t dropped = 0;
  EXPECT_EQ((std::vector<std::string>{"a,1", "c,3"}), open_keyed(f.path, ResultsLog::BadLine::Drop, &dropped));
  EXPECT_EQ(2u, dropped);
  EXPECT_EQ("#header\n" + a + c, slurp(f.path));
  // CutHere: the first bad line and everything after it go
  spit(f.path, "#header\n" + a + b + a + c);
  EXPECT_EQ((std::vector<std::string>{"a,1", "b,2"}), open_keyed(f.path, ResultsLog::BadLine::CutHere, &dropped));
  EXPECT_EQ(2u, dropped);
  EXPECT_EQ("#header\n" + a + b, slurp(f.path));
  // an intact log is left as it is
  EXPECT_EQ((std::vector<std::string>{"a,1", "b,2"}), open_keyed(f.path, ResultsLog::BadLine::CutHere, &dropped));
  EXPECT_EQ(0u, dropped);
}

// a log that is there but cannot be read is an error naming it, never a new log written over it
TEST(ResultsLog, AnUnreadableLogIsAnErrorNotANewLog) {
  TempFile f;
  fs::create_directories(f.path / "inside");
  try {
    ResultsLog log(f.path.string(), "#header", ResultsLog::BadLine::Drop, [](std::string_view, int) { return true; },
                   mismatch);
    ADD_FAILURE() << "no error";
  } catch (const dta::Error& e) {
    EXPECT_EQ(f.path.string() + ": cannot read: is a folder, not a file", std::string(e.what()));
  }
  EXPECT_TRUE(fs::exists(f.path / "inside"));
  fs::remove_all(f.path);
}

TEST(ResultsLog, RefusesALogOfAnotherHeader) {
  TempFile f;
  spit(f.path, "#other\n" + ResultsLog::line("a,1"));
  try {
    open_keyed(f.path, ResultsLog::BadLine::Drop);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ("another log: #other", e.what());
  }
  EXPECT_EQ("#other\n" + ResultsLog::line("a,1"), slurp(f.path));  // untouched
}

TEST(ResultsLog, PassesLineNumbersCountingTheHeader) {
  TempFile f;
  spit(f.path, "#header\n" + ResultsLog::line("a") + ResultsLog::line("b"));
  std::vector<int> lines;
  ResultsLog log(f.path.string(), "#header", ResultsLog::BadLine::Drop,
                 [&](std::string_view, int line) {
                   lines.push_back(line);
                   return true;
                 },
                 mismatch);
  EXPECT_EQ((std::vector<int>{2, 3}), lines);
  EXPECT_TRUE(log.existed());
  EXPECT_EQ(2u, log.kept());
}

}  // namespace
}  // namespace dta
