// Reading spectra from CSV files: with and without header, separators, and every error path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "spectral/color/spectrum_csv.h"

using spectral::readSpectrumCsv;
using spectral::readSpectrumCsvColumn;
namespace fs = std::filesystem;

namespace {

class SpectrumCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("spectral_csv_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string errorOf(const std::string& path, int column = 1) {
    try {
      readSpectrumCsv(path, column);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return {};
  }
  fs::path dir_;
};

TEST_F(SpectrumCsv, WithoutHeader) {
  const auto p = write("a.csv", "400,0.1\n500,0.5\n700,0.9\n");
  const spectral::Spectrum s = readSpectrumCsv(p);
  EXPECT_FLOAT_EQ(s(400.0f), 0.1f);
  EXPECT_FLOAT_EQ(s(450.0f), 0.3f);  // linear between knots
  EXPECT_FLOAT_EQ(s(600.0f), 0.7f);
  // Outside: the end values (reflectance), or zero on request (emission).
  EXPECT_FLOAT_EQ(s(380.0f), 0.1f);
  EXPECT_FLOAT_EQ(s(800.0f), 0.9f);
  const spectral::Spectrum e = readSpectrumCsv(p, 1, /*zeroOutside=*/true);
  EXPECT_EQ(e(380.0f), 0.0f);
  EXPECT_EQ(e(800.0f), 0.0f);
  EXPECT_FLOAT_EQ(e(700.0f), 0.9f);
}

TEST_F(SpectrumCsv, WithHeaderCommentsAndColumns) {
  const auto p = write("b.csv",
                       "# measured 2024\n"
                       "wavelength_nm,\"red\",green\r\n"
                       "\r\n"
                       "400, 0.1, 0.2\r\n"
                       "# a comment between rows\n"
                       "500,0.3,4e-1\r\n");
  EXPECT_FLOAT_EQ(readSpectrumCsv(p)(500.0f), 0.3f);
  EXPECT_FLOAT_EQ(readSpectrumCsv(p, 2)(500.0f), 0.4f);
  EXPECT_FLOAT_EQ(readSpectrumCsvColumn(p, "green")(400.0f), 0.2f);
  EXPECT_FLOAT_EQ(readSpectrumCsvColumn(p, "red")(400.0f), 0.1f);
}

TEST_F(SpectrumCsv, OtherSeparatorsAndBom) {
  EXPECT_FLOAT_EQ(readSpectrumCsv(write("c.csv", "400;1\n500;2\n"))(450.0f), 1.5f);
  EXPECT_FLOAT_EQ(readSpectrumCsv(write("d.tsv", "lambda\tv\n400\t1\n500\t2\n"))(450.0f), 1.5f);
  EXPECT_FLOAT_EQ(readSpectrumCsv(write("e.txt", "  400   1\n  500   2\n"))(450.0f), 1.5f);
  EXPECT_FLOAT_EQ(readSpectrumCsv(write("f.csv", "\xEF\xBB\xBFnm,v\n400,1\n500,2\n"))(450.0f), 1.5f);
}

TEST_F(SpectrumCsv, ErrorsNameTheFileAndLine) {
  std::string e = errorOf((dir_ / "missing.csv").string());
  EXPECT_NE(e.find("cannot open spectrum file"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("No such file"), std::string::npos) << e;

  auto p = write("g.csv", "nm,v\n400,0.1\n500,abc\n");
  e = errorOf(p);
  EXPECT_NE(e.find(p + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number in cell 2, found 'abc'"), std::string::npos) << e;

  p = write("h.csv", "400,0.1\n500,nan\n");
  e = errorOf(p);
  EXPECT_NE(e.find(p + ":2:"), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;

  p = write("i.csv", "400,0.1\n500,0.2\n450,0.3\n");
  e = errorOf(p);
  EXPECT_NE(e.find(p + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("increase strictly: 450 nm follows 500 nm (line 2)"), std::string::npos) << e;

  p = write("j.csv", "400,0.1\n500\n");
  e = errorOf(p);
  EXPECT_NE(e.find(p + ":2: expected at least 2 cells"), std::string::npos) << e;

  p = write("k.csv", "400,0.1\n500,0.2\n");
  e = errorOf(p, 2);
  EXPECT_NE(e.find(p + ":1: expected at least 3 cells"), std::string::npos) << e;
  EXPECT_FALSE(errorOf(p, 0).empty());

  p = write("l.csv", "# only a comment\n\n");
  e = errorOf(p);
  EXPECT_NE(e.find("no data rows"), std::string::npos) << e;

  p = write("m.csv", "nm,v\n0.4,1\n0.5,2\n");  // micrometres by mistake
  e = errorOf(p);
  EXPECT_NE(e.find("do not reach the visible range"), std::string::npos) << e;

  p = write("n.csv", "nm,v\n400,1\nfoo,2\n");  // a second header line
  e = errorOf(p);
  EXPECT_NE(e.find(p + ":3: expected a wavelength in nm"), std::string::npos) << e;

  p = write("o.csv", "nm,v\n-400,1\n");
  EXPECT_NE(errorOf(p).find("positive"), std::string::npos);

  e = errorOf(dir_.string());
  EXPECT_NE(e.find("directory"), std::string::npos) << e;
}

// Issue 9: a spectrum is never negative, as inline samples in the scene file already said; and a
// file that is not a regular one is refused at once (reading /dev/zero never ended).
TEST_F(SpectrumCsv, NegativeValuesAndSpecialFiles) {
  const auto p = write("neg.csv", "nm,v\n400,0.5\n700,-0.5\n");
  std::string e = errorOf(p);
  EXPECT_NE(e.find(p + ":3: expected a non-negative value"), std::string::npos) << e;
  EXPECT_NE(e.find("'-0.5'"), std::string::npos) << e;
  EXPECT_FLOAT_EQ(readSpectrumCsv(write("zero.csv", "400,0\n700,-0\n"))(500.0f), 0.0f);  // −0 is 0
  e = errorOf("/dev/zero");
  EXPECT_NE(e.find("cannot read spectrum file '/dev/zero': it is not a regular file"), std::string::npos) << e;
}

TEST_F(SpectrumCsv, ColumnByNameErrors) {
  const auto p = write("p.csv", "nm,red,green\n400,1,2\n");
  try {
    readSpectrumCsvColumn(p, "blue");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p + ":1: no column named 'blue'"), std::string::npos) << m;
    EXPECT_NE(m.find("'red', 'green'"), std::string::npos) << m;
  }
  const auto q = write("q.csv", "400,1\n");
  EXPECT_THROW(readSpectrumCsvColumn(q, "red"), std::invalid_argument);
}

}  // namespace
