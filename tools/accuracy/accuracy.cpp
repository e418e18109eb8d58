// accuracy -- measures the precision variants (src/variants/variants.h) against the
// exact float64 grid intersection: a fixed set of POVs over data/FIG1.SCN,
// DEMO.SCN, HARD.SCN (70 open positions each, fixed seed) plus the hard
// cases of hard_cases.h.  Writes JSON to stdout:
//   {"povs": n, "variants": {name: {metrics}}, "marks": {name: [columns]}}
// marks: the columns of the crop frame (--frame x,y,deg on DEMO.SCN) whose
// height is off by >= 1 pixel, texture column by >= 2, or style wrong, or
// whose height is >= 2 pixels from the ideal pinhole camera's.
//   accuracy DATA_DIR [--frame x,y,deg]
//   accuracy --suite DATA_DIR   (the scene suite's counts, a markdown table)
//   accuracy --list DATA_DIR N  (a sample of N suite POVs, one a line)
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include "accuracy.h"
#include "hard_cases.h"

using namespace acc;

namespace {

struct Stats {
    long columns = 0, hits = 0, wrong_style = 0, strict_wrong = 0, see_through = 0, spikes = 0, tex_cols = 0;
    long height_off = 0; // columns with any height error
    double tex_max = 0, tex_sum = 0, dist_max = 0, dist_sum = 0, rel_max = 0, rel_sum = 0;
    double height_max = 0, height_sum = 0, ideal_max = 0, ideal_sum = 0;
    long violations = 0;
};

int ideal_height(const World &w, const HeightTables &ht, int x, int y, int pov, int i)
{
    double th = ideal(pov, i);
    Exact e = exact(w, x, y, th);
    if (!e.style) return ht.height[MAX_DISTANCE - 1];
    long d = std::lround(e.length * std::cos(th - pov * M_PI / 720.0));
    d = d < MIN_DISTANCE ? MIN_DISTANCE : d >= MAX_DISTANCE ? MAX_DISTANCE - 1 : d;
    return ht.height[d];
}

void measure(Precision p, const World &w, int x, int y, int a, const HeightTables &ht, Stats *s,
             std::vector<int> *marks)
{
    View v;
    i32 raw[VIEW_W];
    u32 before = range_violations;
    run(p, w, x, y, a, &v, raw);
    s->violations += range_violations - before;
    ColumnCheck c[VIEW_W];
    for (int i = 0; i < VIEW_W; ++i) c[i] = check_column(p, w, x, y, a, i, v, raw, ht);
    for (int i = 0; i < VIEW_W; ++i) {
        const ColumnCheck &k = c[i];
        ++s->columns;
        s->wrong_style += !k.style_ok;
        s->strict_wrong += !k.strict_style;
        s->see_through += k.see_through;
        int ih = std::abs(ht.height[v.slice[i].distance] - ideal_height(w, ht, x, y, a, i));
        s->ideal_max = std::max<double>(s->ideal_max, ih);
        s->ideal_sum += ih;
        bool spike =
            k.height_err >= 2 && (i == 0 || c[i - 1].height_err <= 1) && (i == VIEW_W - 1 || c[i + 1].height_err <= 1);
        s->spikes += spike;
        if (marks && (!k.style_ok || k.see_through || k.height_err >= 1 || k.tex_err >= 2 || ih >= 2))
            marks->push_back(i);
        if (!k.exact_hit || !k.variant_hit) continue;
        ++s->hits;
        s->dist_max = std::max(s->dist_max, k.dist_err);
        s->dist_sum += k.dist_err;
        double rel = k.dist_err / std::max(1.0, k.exact_perp);
        s->rel_max = std::max(s->rel_max, rel);
        s->rel_sum += rel;
        s->height_max = std::max<double>(s->height_max, k.height_err);
        s->height_sum += k.height_err;
        s->height_off += k.height_err > 0;
        if (k.same_wall) {
            ++s->tex_cols;
            s->tex_max = std::max<double>(s->tex_max, k.tex_err);
            s->tex_sum += k.tex_err;
        }
    }
}
} // namespace

// --suite: the counts of tests/unit/test_scenes.cpp's suite, one markdown
// row per map and variant (POVs per kind, columns, hits, ties taken,
// columns accepted within the variant's slack, failures).
int suite(const std::string &data)
{
    std::printf("| map | variant |");
    for (int k = 0; k < KINDS; ++k) std::printf(" %s |", kind_name((Kind)k));
    std::printf(" POVs | columns | hits | other wall of a tie | within slack | failures |\n|---|---|");
    for (int k = 0; k < KINDS + 6; ++k) std::printf("---|");
    std::printf("\n");
    for (const char *f : {"FIG1.SCN", "DEMO.SCN", "HARD.SCN"}) {
        World w;
        if (!w.load(data + "/" + f)) return 1;
        std::vector<SceneCase> cases = scene_cases(w);
        for (int p = 0; p < PRECISIONS; ++p) {
            Tally kinds[KINDS], all;
            for (const SceneCase &c : cases) check_view((Precision)p, w, c.x, c.y, c.angle, &kinds[(int)c.kind]);
            std::printf("| %s | `%s` |", f, PRECISION_NAMES[p]);
            for (int k = 0; k < KINDS; ++k) std::printf(" %ld |", kinds[k].povs), all.add(kinds[k]);
            std::printf(" %ld | %ld | %ld | %ld | %ld | %ld |\n", all.povs, all.columns, all.hits, all.ties, all.slack,
                        all.failures);
        }
    }
    return 0;
}

// --list: scene_sample's POVs, n in all over the three maps, one a line:
// "MAP x y angle kind" (angle in 1/4 degrees), for tests/emu/hardcases.js.
int list(const std::string &data, int n)
{
    const char *const maps[] = {"FIG1.SCN", "DEMO.SCN", "HARD.SCN"};
    for (int m = 0; m < 3; ++m) {
        World w;
        if (!w.load(data + "/" + maps[m])) return 1;
        for (const SceneCase &c : scene_sample(w, n * (m + 1) / 3 - n * m / 3))
            std::printf("%s %d %d %d %s\n", maps[m], c.x, c.y, c.angle, kind_name(c.kind));
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 3 && std::string(argv[1]) == "--suite") return suite(argv[2]);
    if (argc >= 4 && std::string(argv[1]) == "--list") return list(argv[2], std::atoi(argv[3]));
    if (argc < 2) {
        std::fprintf(stderr, "usage: accuracy DATA_DIR [--frame x,y,deg]\n");
        return 2;
    }
    std::string data = argv[1];
    int fx = 1088, fy = 768, fdeg = 45;
    if (argc >= 4 && std::string(argv[2]) == "--frame") std::sscanf(argv[3], "%d,%d,%d", &fx, &fy, &fdeg);
    HeightTables ht;
    build_heights(&ht, HEIGHT_SCALE_DEFAULT);
    std::vector<std::unique_ptr<World>> scenes;
    for (const char *f : {"FIG1.SCN", "DEMO.SCN", "HARD.SCN"}) {
        scenes.push_back(std::make_unique<World>());
        if (!scenes.back()->load(data + "/" + f)) {
            std::fprintf(stderr, "accuracy: cannot load %s/%s\n", data.c_str(), f);
            return 1;
        }
    }
    World synth[2];
    make_pillars(&synth[0]);
    make_open(&synth[1]);
    struct Pov {
        const World *w;
        int x, y, a;
    };
    std::vector<Pov> povs;
    u32 rng = 12345;
    auto next = [&rng] {
        rng = rng * 1103515245u + 12345u;
        return (rng >> 8) & 0xFFFF;
    };
    for (auto &w : scenes)
        for (int n = 0; n < 70;) {
            int x = next() % WORLD, y = next() % WORLD, a = next() % ANGLES;
            if (n % 5 == 1) x &= ~63; // every fifth on an x boundary, then y, then a corner
            if (n % 5 == 2) y &= ~63;
            if (n % 5 == 3) x &= ~63, y &= ~63;
            if (!w->open(x, y) || !w->open(x - 1, y - 1) || !w->open(x - 1, y) || !w->open(x, y - 1)) continue;
            povs.push_back({w.get(), x, y, a});
            ++n;
        }
    long scene_povs = (long)povs.size();
    for (const HardCase &hc : hard_cases()) povs.push_back({&synth[hc.world], hc.x, hc.y, hc.angle});
    std::printf("{\"povs\": %zu, \"scene_povs\": %ld, \"hard_povs\": %zu, \"frame\": [%d, %d, %d], \"variants\": {",
                povs.size(), scene_povs, povs.size() - scene_povs, fx, fy, fdeg);
    std::string marks_json;
    for (int p = 0; p < PRECISIONS; ++p) {
        Stats s;
        for (const Pov &q : povs) measure((Precision)p, *q.w, q.x, q.y, q.a, ht, &s, nullptr);
        std::vector<int> marks;
        Stats frame;
        measure((Precision)p, *scenes[1], fx, fy, (fdeg * DEG) % ANGLES, ht, &frame, &marks);
        std::printf(
            "%s\"%s\": {\"columns\": %ld, \"hits\": %ld, \"wrong_style\": %ld, \"strict_wrong_style\": %ld, "
            "\"see_through\": %ld, \"spikes\": %ld, \"tex_max\": %g, \"tex_mean\": %.4f, \"dist_max\": %.3f, "
            "\"dist_mean\": %.4f, \"rel_max\": %.5f, \"rel_mean\": %.6f, \"height_max\": %g, \"height_mean\": %.4f, "
            "\"height_off\": %ld, \"ideal_height_max\": %g, \"ideal_height_mean\": %.4f, \"range_violations\": %ld}",
            p ? ", " : "", PRECISION_NAMES[p], s.columns, s.hits, s.wrong_style, s.strict_wrong, s.see_through,
            s.spikes, s.tex_max, s.tex_sum / std::max(1L, s.tex_cols), s.dist_max, s.dist_sum / std::max(1L, s.hits),
            s.rel_max, s.rel_sum / std::max(1L, s.hits), s.height_max, s.height_sum / std::max(1L, s.hits),
            s.height_off, s.ideal_max, s.ideal_sum / std::max(1L, s.columns), s.violations);
        marks_json += std::string(p ? ", " : "") + "\"" + PRECISION_NAMES[p] + "\": [";
        for (size_t i = 0; i < marks.size(); ++i) marks_json += (i ? "," : "") + std::to_string(marks[i]);
        marks_json += "]";
    }
    std::printf("}, \"marks\": {%s}}\n", marks_json.c_str());
    return 0;
}
