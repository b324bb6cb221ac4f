#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "figure/compose.h"
#include "figure/demo_figure.h"
#include "figure/text_layout.h"
#include "figure/view.h"
#include "model/error.h"

namespace gyrophase::figure {
namespace {

TEST(View, BasisIsRightHandedAndOrthonormal) {
  for (double az : {-170.0, 0.0, 35.0, 90.0}) {
    for (double el : {-80.0, 0.0, 22.0, 89.0}) {
      const ViewBasis b = BasisOf(Camera{az, el, Point::Zero(), 1.0});
      constexpr double kRounding = 1e-14;  // a few ulps of unit vectors
      EXPECT_NEAR(b.right.norm(), 1.0, kRounding);
      EXPECT_NEAR(b.up.norm(), 1.0, kRounding);
      EXPECT_NEAR(b.right.dot(b.up), 0.0, kRounding);
      EXPECT_NEAR((b.right.cross(b.up) - b.toward_viewer).norm(), 0.0, kRounding);
      EXPECT_GE(b.up.z(), -kRounding);  // world z never points down the screen
    }
  }
}

// AllColoursGrey reads every colour of the description: one figure with a grey value in each
// colour field, then each field alone made coloured (a blue tint), must turn the answer.
TEST(AllColoursGrey, EveryColourFieldCounts) {
  const Rgba grey{0.4, 0.4, 0.4, 1.0}, tint{0.4, 0.4, 0.41, 1.0};
  Figure base;
  base.page.background = Rgba{1.0, 1.0, 1.0, 1.0};
  Polyline line;
  line.points = {Point::Zero(), Point::UnitX()};
  line.stroke.color = grey;
  line.behind = Stroke{grey, 1.0, {}, 0.0};
  base.items.emplace_back(line);
  MarkerSet markers;
  markers.positions = {Point::Zero()};
  markers.style.fill = markers.style.edge = grey;
  markers.behind = markers.style;
  base.items.emplace_back(markers);
  Text text;
  text.utf8 = "x";
  text.color = grey;
  base.items.emplace_back(text);
  Sphere sphere;
  sphere.fill = grey;
  sphere.outline = Stroke{grey, 1.0, {}, 0.0};
  base.items.emplace_back(sphere);
  Mesh mesh;
  mesh.fill = grey;
  base.items.emplace_back(mesh);
  ASSERT_TRUE(AllColoursGrey(base));
  std::vector<std::function<void(Figure&)>> tints = {
      [&](Figure& f) { f.page.background = tint; },
      [&](Figure& f) { std::get<Polyline>(f.items[0]).stroke.color = tint; },
      [&](Figure& f) { std::get<Polyline>(f.items[0]).behind->color = tint; },
      [&](Figure& f) { std::get<MarkerSet>(f.items[1]).style.fill = tint; },
      [&](Figure& f) { std::get<MarkerSet>(f.items[1]).style.edge = tint; },
      [&](Figure& f) { std::get<MarkerSet>(f.items[1]).behind->fill = tint; },
      [&](Figure& f) { std::get<MarkerSet>(f.items[1]).behind->edge = tint; },
      [&](Figure& f) { std::get<Text>(f.items[2]).color = tint; },
      [&](Figure& f) { std::get<Sphere>(f.items[3]).fill = tint; },
      [&](Figure& f) { std::get<Sphere>(f.items[3]).outline->color = tint; },
      [&](Figure& f) { std::get<Mesh>(f.items[4]).fill = tint; },
  };
  for (std::size_t i = 0; i < tints.size(); ++i) {
    Figure f = base;
    tints[i](f);
    EXPECT_FALSE(AllColoursGrey(f)) << "field " << i;
  }
  // Alpha is not a colour: a translucent grey is grey.
  Figure translucent = base;
  std::get<Text>(translucent.items[2]).color.a = 0.3;
  EXPECT_TRUE(AllColoursGrey(translucent));
}

TEST(Validate, RejectsWhatCannotBeDrawn) {
  EXPECT_NO_THROW(ValidateFigure(DemoFigure()));
  Figure bad_view = DemoFigure();
  std::get<Polyline>(bad_view.items[1]).view = 3;
  EXPECT_THROW(ValidateFigure(bad_view), InputError);
  Figure odd_dash = DemoFigure();
  std::get<Polyline>(odd_dash.items[1]).stroke.dash_pt = {1.0};
  EXPECT_THROW(ValidateFigure(odd_dash), InputError);
  Figure nan_point = DemoFigure();
  std::get<Polyline>(nan_point.items[1]).points[0].x() = std::nan("");
  EXPECT_THROW(ValidateFigure(nan_point), InputError);
  Figure zero_dpi = DemoFigure();
  zero_dpi.page.dpi = 0.0;
  EXPECT_THROW(ValidateFigure(zero_dpi), InputError);
}

TEST(Text, DecodesUtf8AndReplacesMalformedBytes) {
  EXPECT_EQ(DecodeUtf8("aΩ₁"), std::u32string(U"aΩ₁"));
  EXPECT_EQ(DecodeUtf8("a\xff"), std::u32string(U"a\uFFFD"));
  EXPECT_EQ(DecodeUtf8("\xe2\x82"), std::u32string(U"\uFFFD\uFFFD"));
}

TEST(Text, LayoutIsInEmsAndKerned) {
  const FontSet fonts;
  const GlyphRun av = fonts.Layout(Font::kSans, "AV");
  const GlyphRun a = fonts.Layout(Font::kSans, "A"), v = fonts.Layout(Font::kSans, "V");
  EXPECT_LT(av.advance_em, a.advance_em + v.advance_em);  // DejaVu kerns "AV"
  EXPECT_GT(av.metrics.cap_height, 0.6);
  EXPECT_LT(av.metrics.cap_height, 0.8);
  EXPECT_DOUBLE_EQ(AlignmentOffsetX(HAlign::kRight, av), -av.advance_em);
}

TEST(Text, MissingFontNamesThePackage) {
  const FontSet fonts("/nonexistent");
  try {
    fonts.Layout(Font::kSans, "x");
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("fonts-dejavu-core"), std::string::npos);
  }
}

// SideBySide: panel k's page-frame items shift right by the widths before it, its views are
// renumbered, the static items of all panels come first (panel order), then the rest; the
// result's static layer counts them and has no key yet; notes are kept in order.
TEST(Compose, SideBySidePutsEveryPanelsStaticItemsFirst) {
  const auto panel = [](double width_in, const std::string& name, std::size_t static_items) {
    Figure f;
    f.page = {width_in, 1.0, 72.0, kWhite};
    f.views.push_back(
        {Camera{0.0, 0.0, Point::Zero(), 1.0}, Rect{0.0, 0.0, 72.0 * width_in, 72.0}});
    for (int i = 0; i < 3; ++i) {
      Text t;
      t.utf8 = name + std::to_string(i);
      t.anchor = Point(10.0 * i, 5.0, 0.0);
      f.items.emplace_back(t);
    }
    Text in_view;
    in_view.utf8 = name + "v";
    in_view.view = 0;
    f.items.emplace_back(in_view);
    f.static_layer.items = static_items;
    f.notes.push_back(name);
    return f;
  };
  const Figure out = SideBySide({panel(2.0, "a", 2), panel(1.0, "b", 1)});
  EXPECT_DOUBLE_EQ(out.page.width_in, 3.0);
  ASSERT_EQ(out.views.size(), 2u);
  EXPECT_DOUBLE_EQ(out.views[1].viewport.x, 144.0);
  std::vector<std::string> order;
  for (const Item& item : out.items) order.push_back(std::get<Text>(item).utf8);
  EXPECT_EQ(order, (std::vector<std::string>{"a0", "a1", "b0", "a2", "av", "b1", "b2", "bv"}));
  EXPECT_EQ(out.static_layer.items, 3u);
  EXPECT_EQ(out.static_layer.key, 0u);
  EXPECT_DOUBLE_EQ(std::get<Text>(out.items[2]).anchor.x(), 144.0);  // b0 shifted by 2 in
  EXPECT_EQ(std::get<Text>(out.items[7]).view, 1);                   // bv in b's view
  EXPECT_EQ(out.notes, (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace gyrophase::figure
