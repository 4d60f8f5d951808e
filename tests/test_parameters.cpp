// Parameter files: good inputs (the reference BicycleParameters files in runtime/data/bicycles)
// read correctly, and bad inputs fail with a message that names the file and the field.
#include "bikedyn/io/bicycle_parameters.hpp"
#include "bikedyn/io/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace bikedyn::test {
namespace {

namespace fs = std::filesystem;

const std::string kBicycles = std::string(BIKEDYN_DATA_DIR) + "/bicycles";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch folder per test process.
class ParameterFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bikedyn_parameters_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The benchmark file with `field`'s line replaced by `line` (removed if empty).
  std::string benchmark_with(const std::string& field, const std::string& line) {
    std::istringstream in(read_text(kBicycles + "/BenchmarkBenchmark.txt"));
    std::string out, l;
    bool found = false;
    while (std::getline(in, l)) {
      if (l.rfind(field + " =", 0) == 0) {
        found = true;
        if (!line.empty()) out += line + "\n";
      } else {
        out += l + "\n";
      }
    }
    EXPECT_TRUE(found) << field;
    return out;
  }
  fs::path dir_;
};

// The message of the std::exception `f` throws, or a failure.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

void expect_names(const std::string& message, const std::string& path, const std::string& field) {
  EXPECT_NE(message.find(path), std::string::npos) << "the message does not name the file: " << message;
  EXPECT_NE(message.find(field), std::string::npos) << "the message does not name " << field << ": " << message;
}

// ---- Good inputs ------------------------------------------------------------------------------

// The benchmark bicycle's Table 1 (Meijaard et al. 2007), written out here.
const std::map<std::string, double> kTable1{
    {"w", 1.02},      {"c", 0.08},       {"lambda", M_PI / 10}, {"g", 9.81},     {"rR", 0.3},
    {"mR", 2.0},      {"IRxx", 0.0603},  {"IRyy", 0.12},        {"xB", 0.3},     {"zB", -0.9},
    {"mB", 85.0},     {"IBxx", 9.2},     {"IByy", 11.0},        {"IBzz", 2.8},   {"IBxz", 2.4},
    {"xH", 0.9},      {"zH", -0.7},      {"mH", 4.0},           {"IHxx", 0.05892}, {"IHyy", 0.06},
    {"IHzz", 0.00708}, {"IHxz", -0.00756}, {"rF", 0.35},        {"mF", 3.0},     {"IFxx", 0.1405},
    {"IFyy", 0.28}};

TEST_F(ParameterFileTest, BenchmarkFileGivesTableOne) {
  const BicycleParameters p = read_bicycle_parameters(kBicycles + "/BenchmarkBenchmark.txt");
  const BicycleParameters b = BicycleParameters::benchmark();
  ASSERT_EQ(kTable1.size(), 26u);
  for (const auto& [name, value] : kTable1) {
    EXPECT_NEAR(p[name], value, 1e-15 * std::fabs(value)) << name;
    EXPECT_NEAR(b[name], value, 1e-15 * std::fabs(value)) << name;
  }
}

// Every field of every reference file, against the file's text read here line by line.
TEST_F(ParameterFileTest, ReferenceFilesReadFieldByField) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kBicycles)) {
    if (entry.path().extension() != ".txt") continue;
    ++files;
    const std::string path = entry.path().string();
    const BicycleParameters p = read_bicycle_parameters(path);
    EXPECT_NO_THROW(validate(p, path));
    std::istringstream in(read_text(path));
    std::string line;
    int fields = 0;
    while (std::getline(in, line)) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      std::string name = line.substr(0, eq);
      name.erase(name.find_last_not_of(' ') + 1);
      if (name == "lam") name = "lambda";
      const double value = std::stod(line.substr(eq + 1));  // stops at "+/-"
      EXPECT_EQ(p[name], value) << path << ": " << name;
      ++fields;
    }
    EXPECT_EQ(fields, 26) << path;
  }
  EXPECT_GE(files, 2);
}

// ---- Bad BicycleParameters files ---------------------------------------------------------------

TEST_F(ParameterFileTest, BicycleFileWithMissingField) {
  const std::string path = write("missing.txt", benchmark_with("IBxz", ""));
  expect_names(error_of([&] { read_bicycle_parameters(path); }), path, "IBxz");
}

TEST_F(ParameterFileTest, BicycleFileWithUnknownField) {
  const std::string path = write("unknown.txt", benchmark_with("mB", "mB = 85.0\nmRider = 70.0"));
  expect_names(error_of([&] { read_bicycle_parameters(path); }), path, "mRider");
}

TEST_F(ParameterFileTest, BicycleFileWithDuplicateField) {
  const std::string twice = write("twice.txt", benchmark_with("mB", "mB = 85.0\nmB = 86.0"));
  expect_names(error_of([&] { read_bicycle_parameters(twice); }), twice, "mB");
  // lam and lambda are one field.
  const std::string both = write("lam_lambda.txt", benchmark_with("lam", "lam = 0.3\nlambda = 0.3"));
  expect_names(error_of([&] { read_bicycle_parameters(both); }), both, "lambda");
}

TEST_F(ParameterFileTest, BicycleFileWithNaNOrInfinity) {
  for (const char* v : {"nan", "NaN+/-0.0", "inf", "-inf+/-0.1", "0.1+/-nan"}) {
    const std::string path = write("nan.txt", benchmark_with("IHxx", std::string("IHxx = ") + v));
    expect_names(error_of([&] { read_bicycle_parameters(path); }), path, "IHxx");
  }
}

TEST_F(ParameterFileTest, BicycleFileWithTextForANumber) {
  for (const char* v : {"heavy", "", "85.0 kg", "8 5"}) {
    const std::string path = write("text.txt", benchmark_with("mB", std::string("mB = ") + v));
    expect_names(error_of([&] { read_bicycle_parameters(path); }), path, "mB");
  }
}

TEST_F(ParameterFileTest, BicycleFileWithNegativeMass) {
  for (const char* f : {"mR", "mB", "mH", "mF"}) {
    const std::string path = write("negative.txt", benchmark_with(f, std::string(f) + " = -2.0+/-0.0"));
    expect_names(error_of([&] { read_bicycle_parameters(path); }), path, f);
  }
  const std::string zero = write("zero.txt", benchmark_with("mF", "mF = 0.0"));
  expect_names(error_of([&] { read_bicycle_parameters(zero); }), zero, "mF");
}

TEST_F(ParameterFileTest, BicycleFileWithInertiaViolatingTheTriangleInequality) {
  // Rear wheel: polar moment above twice the diametral one.
  const std::string wheel = write("wheel.txt", benchmark_with("IRyy", "IRyy = 0.13"));
  expect_names(error_of([&] { read_bicycle_parameters(wheel); }), wheel, "IRyy");
  // Rear frame: positive definite (principal moments 10, 2 in the xz-plane) but IByy = 20
  // exceeds their sum, which no mass distribution gives.
  const std::string frame = write("frame.txt", benchmark_with("IByy", "IByy = 20.0"));
  const std::string m = error_of([&] { read_bicycle_parameters(frame); });
  expect_names(m, frame, "IByy");
  EXPECT_NE(m.find("triangle"), std::string::npos) << m;
}

TEST_F(ParameterFileTest, BicycleFileWithTensorNotPositiveDefinite) {
  // Front frame: IHxx IHzz = 4.2e-4 < IHxz^2 = 1e-2.
  const std::string path = write("not_pd.txt", benchmark_with("IHxz", "IHxz = 0.1"));
  const std::string m = error_of([&] { read_bicycle_parameters(path); });
  expect_names(m, path, "IHxz");
  EXPECT_NE(m.find("positive definite"), std::string::npos) << m;
  const std::string negative = write("negative_moment.txt", benchmark_with("IBzz", "IBzz = -2.8"));
  expect_names(error_of([&] { read_bicycle_parameters(negative); }), negative, "IBzz");
}

TEST_F(ParameterFileTest, MissingFileIsNamed) {
  const std::string path = (dir_ / "no_such_file.txt").string();
  expect_names(error_of([&] { read_bicycle_parameters(path); }), path, "no_such_file");
}

// ---- Generic parameter files (runtime/parameters.*) -------------------------------------------

const char* const kNames[] = {"m", "Ixx", "Iyy", "r", nullptr};

TEST_F(ParameterFileTest, GenericFileAppliesByName) {
  const std::string path = write("good.txt", "# a wheel\nm = 2.5\nr = 0.35+/-0.01  # measured\n\nIxx=0.07\n");
  const ParameterFile f = read_parameter_file(path);
  double p[4] = {1, 2, 3, 4};
  apply_parameters(f, kNames, p);
  EXPECT_EQ(p[0], 2.5);
  EXPECT_EQ(p[1], 0.07);
  EXPECT_EQ(p[2], 3.0);  // not in the file: unchanged
  EXPECT_EQ(p[3], 0.35);
  EXPECT_EQ(f.values.at("r").uncertainty, 0.01);
  EXPECT_EQ(f.get("m"), 2.5);
}

TEST_F(ParameterFileTest, GenericFileWithMissingField) {
  const std::string path = write("missing.txt", "m = 2.0\n");
  const ParameterFile f = read_parameter_file(path);
  expect_names(error_of([&] { f.get("Iyy"); }), path, "Iyy");
}

TEST_F(ParameterFileTest, GenericFileWithUnknownField) {
  const std::string path = write("unknown.txt", "m = 2.0\nmass = 2.0\n");
  const ParameterFile f = read_parameter_file(path);
  double p[4] = {};
  const std::string m = error_of([&] { apply_parameters(f, kNames, p); });
  expect_names(m, path, "mass");
  EXPECT_NE(m.find(":2:"), std::string::npos) << "the line is named: " << m;
  // Listed as ignored, it is not an error.
  EXPECT_NO_THROW(apply_parameters(f, kNames, p, {}, {"mass"}));
}

TEST_F(ParameterFileTest, GenericFileWithDuplicateField) {
  const std::string path = write("twice.txt", "m = 2.0\nr = 0.3\nm = 2.1\n");
  expect_names(error_of([&] { read_parameter_file(path); }), path, "m");
}

TEST_F(ParameterFileTest, GenericFileWithNaN) {
  for (const char* v : {"nan", "inf", "1e999", "2.0+/-nan"}) {
    const std::string path = write("nan.txt", std::string("Iyy = ") + v + "\n");
    expect_names(error_of([&] { read_parameter_file(path); }), path, "Iyy");
  }
}

TEST_F(ParameterFileTest, GenericFileWithMalformedLines) {
  const std::string no_equals = write("no_equals.txt", "m 2.0\n");
  EXPECT_NE(error_of([&] { read_parameter_file(no_equals); }).find(no_equals + ":1"), std::string::npos);
  const std::string no_name = write("no_name.txt", "m = 2.0\n = 3.0\n");
  EXPECT_NE(error_of([&] { read_parameter_file(no_name); }).find(no_name + ":2"), std::string::npos);
  const std::string text = write("text.txt", "r = 0.3m\n");
  expect_names(error_of([&] { read_parameter_file(text); }), text, "r");
}

}  // namespace
}  // namespace bikedyn::test
