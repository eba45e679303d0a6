// A shortened run of each study: the outputs exist, have the documented
// format, and hold finite numbers in a plausible range.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>



TEST_CASE("study_beam --quick writes Table 2 in the documented format", "[study]") {
    // The tests run in build/; the study reads studies/scenes/ from the top.
    REQUIRE(std::system("cd .. && rm -rf build/test-reports && build/study_beam --quick --out build/test-reports/beam 2>/dev/null") == 0);
    std::ifstream in("test-reports/beam/table2.csv");
    REQUIRE(in.good());
    std::string header;
    std::getline(in, header);
    CHECK(header == "beam,mesh,analytic_max_m,paper_max_m,predicted_max_m,max_diff_pct,analytic_freq_hz,paper_freq_hz,"
                    "predicted_freq_hz,freq_diff_pct");
    std::vector<std::string> beams;
    std::string line;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::vector<std::string> f;
        std::string x;
        while (std::getline(ss, x, ',')) f.push_back(x);
        REQUIRE(f.size() == 10);
        beams.push_back(f[0]);
        for (int k : {2, 3, 4, 5, 6, 7, 8, 9}) CHECK(std::isfinite(std::stod(f[k])));
        double analyticMax = std::stod(f[2]), predictedMax = std::stod(f[4]);
        double analyticF = std::stod(f[6]), predictedF = std::stod(f[8]);
        // Coarse and short, but the physics must be there: within 40% of beam theory.
        CHECK(predictedMax > 0.6 * analyticMax);
        CHECK(predictedMax < 1.4 * analyticMax);
        CHECK(predictedF > 0.6 * analyticF);
        CHECK(predictedF < 1.4 * analyticF);
    }
    CHECK(beams == std::vector<std::string>{"10x5", "20x5", "40x5"});
    for (const char* f : {"table2.md", "table2.tex", "fig8_beam10x5.csv", "fig9_beam40x5.csv", "README.md"})
        CHECK(std::ifstream(std::string("test-reports/beam/") + f).good());
}
