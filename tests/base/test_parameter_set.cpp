#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dpem/base/parameter_set.hpp"

namespace base = dpem::base;

namespace {

struct Params {
  double mass = 1500.0;
  int gears = 5;
  bool start_stop = true;
  std::string mode = "willans";
  std::string map;
  std::vector<double> ratios = {13.0, 8.2};
};

base::ParameterSet Declare(Params& p) {
  base::ParameterSet s;
  s.Section("vehicle", "The vehicle body.");
  s.Number("vehicle.mass", &p.mass, 100.0, 1e5, "kg", "Test mass");
  s.Integer("gearbox.gears", &p.gears, 1, 12, "Number of gears");
  s.Flag("engine.start_stop", &p.start_stop, "Engine may stop at rest");
  s.Choice("engine.model", &p.mode, {"willans", "map"}, "Engine model");
  s.Path("engine.map", &p.map, "Fuel map CSV");
  s.NumberList("gearbox.ratios", &p.ratios, 0.1, 50.0, 1, 12, "-", "Overall ratios");
  return s;
}

std::string LoadError(const std::string& toml) {
  Params p;
  base::ParameterSet s = Declare(p);
  try {
    s.LoadString(toml, "car.toml", "/configs");
  } catch (const base::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParameterSet, LoadsEveryKind) {
  Params p;
  base::ParameterSet s = Declare(p);
  s.LoadString(
      "[vehicle]\nmass = 1200\n[gearbox]\ngears = 6\nratios = [10.0, 6, 4.5]\n"
      "[engine]\nstart_stop = false\nmodel = \"map\"\nmap = \"maps/fuel.csv\"\n",
      "car.toml", "/configs");
  EXPECT_EQ(p.mass, 1200.0);  // an integer is accepted for a number
  EXPECT_EQ(p.gears, 6);
  EXPECT_FALSE(p.start_stop);
  EXPECT_EQ(p.mode, "map");
  EXPECT_EQ(p.map, "/configs/maps/fuel.csv");  // relative to the TOML file
  EXPECT_EQ(p.ratios, (std::vector<double>{10.0, 6.0, 4.5}));
}

TEST(ParameterSet, DottedKeysAndDataPrefix) {
  Params p;
  base::ParameterSet s = Declare(p);
  s.LoadString("vehicle.mass = 999.5\nengine.map = \"data:components/x.csv\"\n", "x.toml", "/c");
  EXPECT_EQ(p.mass, 999.5);
  EXPECT_EQ(p.map, "data:components/x.csv");  // resolved against the data directory when used
}

TEST(ParameterSet, ErrorsNameFileLineKeyAndRange) {
  EXPECT_EQ(LoadError("[vehicle]\nmass = 50\n"),
            "car.toml:2: key 'vehicle.mass' = 50.0 is out of range: expected a number from 100.0 "
            "to 100000.0 kg");
  EXPECT_EQ(LoadError("[vehicle]\nmas = 1500\n"),
            "car.toml:2: unknown key 'vehicle.mas'; known keys in [vehicle]: mass");
  EXPECT_NE(LoadError("[vehicel]\nmass = 1\n")
                .find("unknown table [vehicel]; known tables: vehicle, gearbox, engine"),
            std::string::npos);
  EXPECT_EQ(LoadError("[gearbox]\ngears = 2.5\n"),
            "car.toml:2: key 'gearbox.gears': expected an integer from 1 to 12, got a number");
  EXPECT_EQ(
      LoadError("[gearbox]\ngears = 40\n"),
      "car.toml:2: key 'gearbox.gears' = 40 is out of range: expected an integer from 1 to 12");
  EXPECT_NE(
      LoadError("[engine]\nmodel = \"diesel\"\n").find("expected one of \"willans\", \"map\""),
      std::string::npos);
  EXPECT_NE(LoadError("[engine]\nstart_stop = 1\n").find("expected true or false, got a number"),
            std::string::npos);
  EXPECT_NE(LoadError("[gearbox]\nratios = []\n").find("has 0 values"), std::string::npos);
  EXPECT_NE(LoadError("[gearbox]\nratios = [1.0, 99.0]\n").find("value 2 = 99.0 is out of range"),
            std::string::npos);
  EXPECT_NE(LoadError("[vehicle]\nmass = \n").find("car.toml:2"), std::string::npos);  // syntax
  EXPECT_NE(LoadError("[vehicle]\nmass = \"heavy\"\n").find("got a string"), std::string::npos);
}

// toml++ gives no double for an integer beyond 2^53; the fuzz harness found that this once threw
// std::bad_optional_access, past every handler, instead of the range error.
TEST(ParameterSet, AnIntegerBeyondTwoToTheFiftyThreeIsARangeErrorNotACrash) {
  EXPECT_EQ(LoadError("[vehicle]\nmass = 9007199254740993\n"),
            "car.toml:2: key 'vehicle.mass' = 9007199254740992.0 is out of range: expected a "
            "number from 100.0 to 100000.0 kg");
  EXPECT_NE(LoadError("[gearbox]\nratios = [2, -9223372036854775808]\n")
                .find("key 'gearbox.ratios', value 2 = -9.2233720368547758e+18 is out of range"),
            std::string::npos);
  EXPECT_NE(LoadError("[gearbox]\nratios = 9223372036854775807\n")
                .find("key 'gearbox.ratios', value 1 = 9.2233720368547758e+18 is out of range"),
            std::string::npos);
}

TEST(ParameterSet, MissingFileIsNamed) {
  Params p;
  base::ParameterSet s = Declare(p);
  try {
    s.LoadFile("/nonexistent/car.toml");
    FAIL();
  } catch (const base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/car.toml"), std::string::npos);
  }
}

TEST(ParameterSet, WrittenTomlReadsBackToTheSameValues) {
  Params original;
  original.mass = 1234.5678;
  original.ratios = {3.25, 1e-1};
  original.map = "data:components/a.csv";
  const std::string toml = Declare(original).ToToml();
  Params copy;
  copy.mass = 1.0;
  copy.ratios.clear();
  base::ParameterSet s = Declare(copy);
  s.LoadString(toml, "written.toml", "/x");
  EXPECT_EQ(copy.mass, original.mass);
  EXPECT_EQ(copy.ratios, original.ratios);
  EXPECT_EQ(copy.gears, original.gears);
  EXPECT_EQ(copy.map, original.map);
  EXPECT_NE(toml.find("# The vehicle body."), std::string::npos);
  EXPECT_NE(toml.find("# Test mass (a number from 100.0 to 100000.0 kg)"), std::string::npos);
}

TEST(ParameterSet, ValidateChecksValuesSetInCode) {
  Params p;
  base::ParameterSet s = Declare(p);
  p.gears = 0;
  EXPECT_THROW(s.Validate(), base::ConfigError);
}

namespace {

// A table's own check (each value in range, wrong together) names the file, line and key.
TEST(ParameterSet, ATablesCheckNamesTheFileLineAndKeyOfWhatItRefuses) {
  Params p;
  base::ParameterSet s = Declare(p);
  s.Check("gearbox", [&p] {
    for (std::size_t i = 1; i < p.ratios.size(); ++i) {
      if (p.ratios[i] >= p.ratios[i - 1]) {
        throw std::invalid_argument("GearboxParams.ratios[" + std::to_string(i) +
                                    "]: must lie below the ratio before it");
      }
    }
    if (p.gears > 6 && p.ratios.size() < 3) throw std::invalid_argument("too few ratios");
  });
  const auto error = [&s](const std::string& toml) -> std::string {
    try {
      s.LoadString(toml, "car.toml");
    } catch (const base::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("[gearbox]\ngears = 5\nratios = [13.0, 14.0]\n"),
            "car.toml:3: key 'gearbox.ratios', element 2: must lie below the ratio before it");
  // A message without a field names the table at its first key in the file.
  EXPECT_EQ(error("[gearbox]\nratios = [13.0, 8.0]\ngears = 8\n"),
            "car.toml:2: [gearbox]: too few ratios");
  // A file that sets no key of the table leaves it to the defaults: no check runs.
  p.ratios = {1.0, 2.0};
  EXPECT_EQ(error("[vehicle]\nmass = 1200\n"), "");
}

}  // namespace
