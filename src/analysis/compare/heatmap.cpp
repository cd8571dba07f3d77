#include "src/analysis/compare/heatmap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace shadelab::compare {

namespace {

// matplotlib's magma / inferno / viridis (lib/matplotlib/_cm_listed.py, van der Walt and
// Smith), entries 0, 16, 32, ..., 240 and 255 of the 256-entry tables.
using Rgb = std::array<float, 3>;
constexpr Rgb kMagma[17] = {
    {0.001462f, 0.000466f, 0.013866f}, {0.039608f, 0.031090f, 0.133515f}, {0.113094f, 0.065492f, 0.276784f},
    {0.211718f, 0.061992f, 0.418647f}, {0.316654f, 0.071690f, 0.485380f}, {0.414709f, 0.110431f, 0.504662f},
    {0.512831f, 0.148179f, 0.507648f}, {0.613617f, 0.181811f, 0.498536f}, {0.716387f, 0.214982f, 0.475290f},
    {0.816914f, 0.255895f, 0.436461f}, {0.904281f, 0.319610f, 0.388137f}, {0.960949f, 0.418323f, 0.359630f},
    {0.986700f, 0.535582f, 0.382210f}, {0.996096f, 0.653659f, 0.446213f}, {0.996898f, 0.769591f, 0.534892f},
    {0.992440f, 0.884330f, 0.640099f}, {0.987053f, 0.991438f, 0.749504f}};
constexpr Rgb kInferno[17] = {
    {0.001462f, 0.000466f, 0.013866f}, {0.042253f, 0.028139f, 0.141141f}, {0.129285f, 0.047293f, 0.290788f},
    {0.238273f, 0.036621f, 0.396353f}, {0.341500f, 0.062325f, 0.429425f}, {0.441207f, 0.099338f, 0.431594f},
    {0.540920f, 0.134729f, 0.415123f}, {0.640135f, 0.171438f, 0.381065f}, {0.735683f, 0.215906f, 0.330245f},
    {0.822386f, 0.275197f, 0.266085f}, {0.894305f, 0.353399f, 0.193584f}, {0.946965f, 0.449191f, 0.115272f},
    {0.978422f, 0.557937f, 0.034931f}, {0.987874f, 0.675267f, 0.065257f}, {0.974638f, 0.797692f, 0.206332f},
    {0.947594f, 0.917399f, 0.410665f}, {0.988362f, 0.998364f, 0.644924f}};
constexpr Rgb kViridis[17] = {
    {0.267004f, 0.004874f, 0.329415f}, {0.282327f, 0.094955f, 0.417331f}, {0.278826f, 0.175490f, 0.483397f},
    {0.258965f, 0.251537f, 0.524736f}, {0.229739f, 0.322361f, 0.545706f}, {0.199430f, 0.387607f, 0.554642f},
    {0.172719f, 0.448791f, 0.557885f}, {0.149039f, 0.508051f, 0.557250f}, {0.127568f, 0.566949f, 0.550556f},
    {0.120638f, 0.625828f, 0.533488f}, {0.157851f, 0.683765f, 0.501686f}, {0.246070f, 0.738910f, 0.452024f},
    {0.369214f, 0.788888f, 0.382914f}, {0.515992f, 0.831158f, 0.294279f}, {0.678489f, 0.863742f, 0.189503f},
    {0.845561f, 0.887322f, 0.099702f}, {0.993248f, 0.906157f, 0.143936f}};
// The table index of each control point.
constexpr int kControlIndex[17] = {0,   16,  32,  48,  64,  80,  96,  112, 128,
                                   144, 160, 176, 192, 208, 224, 240, 255};

// 5x7 glyphs, one byte per row, bit 4 = leftmost column.
struct Glyph {
  char ch;
  unsigned char rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}}, {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}}, {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}}, {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
    {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}}, {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
};
constexpr unsigned char kUnknownGlyph[7] = {0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F};
constexpr int kGlyphW = 5, kGlyphH = 7, kAdvance = 6;

// `exponent`: the 'e' of a number such as 1.5e-06 keeps its lower-case glyph.
const unsigned char* glyphRows(char ch, bool exponent) {
  if (!(ch == 'e' && exponent) && ch >= 'a' && ch <= 'z') ch = char(ch - 'a' + 'A');
  for (const Glyph& g : kFont)
    if (g.ch == ch) return g.rows;
  return kUnknownGlyph;
}

void fillRect(Image& img, int x0, int y0, int x1, int y1, const Rgb& c) {
  for (int y = std::max(0, y0); y < std::min(img.height(), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width(), x1); ++x)
      for (int k = 0; k < 3; ++k) img.at(x, y, k) = c[std::size_t(k)];
}

constexpr Rgb kBackground = {0.08f, 0.08f, 0.08f};
constexpr Rgb kText = {0.95f, 0.95f, 0.95f};
constexpr Rgb kMaskedOut = {0.35f, 0.35f, 0.35f};

}  // namespace

std::optional<Colormap> parseColormap(const std::string& name) {
  if (name == "magma") return Colormap::Magma;
  if (name == "viridis") return Colormap::Viridis;
  if (name == "inferno") return Colormap::Inferno;
  if (name == "gray" || name == "grey") return Colormap::Gray;
  return std::nullopt;
}

std::array<float, 3> colormapColor(Colormap map, double t) {
  if (std::isnan(t)) t = 1.0;
  t = std::clamp(t, 0.0, 1.0);
  if (map == Colormap::Gray) return {float(t), float(t), float(t)};
  const Rgb* table = map == Colormap::Magma ? kMagma : map == Colormap::Inferno ? kInferno : kViridis;
  const double index = t * 255.0;
  int seg = 0;
  while (seg < 15 && index > kControlIndex[seg + 1]) ++seg;
  const double u = (index - kControlIndex[seg]) / double(kControlIndex[seg + 1] - kControlIndex[seg]);
  Rgb c;
  for (std::size_t k = 0; k < 3; ++k) c[k] = float((1.0 - u) * table[seg][k] + u * table[seg + 1][k]);
  return c;
}

int textWidth(const std::string& text, int scale) {
  return text.empty() ? 0 : (int(text.size()) * kAdvance - 1) * scale;
}

int drawText(Image& image, int x, int y, const std::string& text, int scale,
             const std::array<float, 3>& color) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool afterDigit = i > 0 && (std::isdigit((unsigned char)text[i - 1]) || text[i - 1] == '.');
    const bool beforeSign = i + 1 < text.size() && (text[i + 1] == '-' || text[i + 1] == '+');
    const unsigned char* rows = glyphRows(text[i], afterDigit && beforeSign);
    for (int r = 0; r < kGlyphH; ++r)
      for (int col = 0; col < kGlyphW; ++col)
        if (rows[r] & (0x10 >> col))
          fillRect(image, x + col * scale, y + r * scale, x + (col + 1) * scale, y + (r + 1) * scale, color);
    x += kAdvance * scale;
  }
  return x;
}

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

Image renderHeatmap(const Image& errorMap, const HeatmapOptions& options, const PixelMask& mask,
                    HeatmapLayout* layoutOut) {
  const int w = errorMap.width(), h = errorMap.height();
  double scaleMax = options.scaleMax;
  if (!(scaleMax > 0)) {
    scaleMax = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double v = errorMap.at(x, y, 0);
        if (mask.included(x, y) && std::isfinite(v)) scaleMax = std::max(scaleMax, v);
      }
    if (!(scaleMax > 0)) scaleMax = 1;
  }

  HeatmapLayout L;
  L.scaleMax = scaleMax;
  L.mapWidth = w;
  L.mapHeight = h;
  // glyphs grow with the image so the legend reads at the size the image is viewed at;
  // 270 pixels per glyph pixel keeps the canvas at least 260 * scale wide
  L.glyphScale = std::clamp(w / 270, 1, 16);
  const int s = L.glyphScale, margin = 4 * s, textH = kGlyphH * s, barH = 10 * s;
  const int canvasW = std::max(w, 260 * s);
  const int stripH = margin + textH + margin + barH + 2 * s + s + textH + margin;
  Image out(canvasW, h + stripH, {"R", "G", "B"}, kBackground[0]);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = errorMap.at(x, y, 0);
      const Rgb c = !mask.included(x, y) ? kMaskedOut
                    : std::isfinite(v)   ? colormapColor(options.colormap, v / scaleMax)
                                         : colormapColor(options.colormap, 1.0);
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = c[std::size_t(k)];
    }

  L.titleY = h + margin;
  L.barY0 = L.titleY + textH + margin;
  L.barY1 = L.barY0 + barH;
  L.barX0 = margin + 2 * kAdvance * s;  // room for half of the first label
  L.barX1 = canvasW - margin - 2 * kAdvance * s;
  L.labelsY = L.barY1 + 2 * s + s;
  drawText(out, margin, L.titleY, options.title + "  scale 0.." + tickLabel(scaleMax), s, kText);
  for (int x = L.barX0; x < L.barX1; ++x)
    fillRect(
        out, x, L.barY0, x + 1, L.barY1,
        colormapColor(options.colormap, double(x - L.barX0) / double(std::max(1, L.barX1 - L.barX0 - 1))));
  for (int i = 0; i <= 4; ++i) {
    const int tx = L.barX0 + int(std::lround(double(L.barX1 - 1 - L.barX0) * i / 4.0));
    fillRect(out, tx, L.barY1, tx + s, L.barY1 + 2 * s, kText);
    const std::string label = tickLabel(scaleMax * i / 4.0);
    const int lw = textWidth(label, s);
    const int lx = std::clamp(tx - lw / 2, 0, canvasW - lw);
    drawText(out, lx, L.labelsY, label, s, kText);
  }
  if (layoutOut) *layoutOut = L;
  return out;
}

}  // namespace shadelab::compare
