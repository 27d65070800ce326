// Helpers of the report: every table, figure and number that comes from a
// measurement is read here from docs/report/data/, never typed into the
// text. Tables are drawn only by `data-table`, from one CSV file each, cell
// by cell, so tests/report.rs can check the PDF against those files.

#let data = "/docs/report/data/"
#let numbers = json(data + "numbers.json")
#let meta = numbers.meta

// A table from data/tables/NAME.csv, printed verbatim (the summariser has
// already formatted every cell). `groups` puts a spanning header row above
// the CSV's own header: an array of (title, columns) pairs.
#let data-table(name, groups: none, text-cols: (0,), size: 7.5pt) = {
  let rows = csv(data + "tables/" + name + ".csv")
  let header = rows.first()
  let body = rows.slice(1)
  let n = header.len()
  set text(size: size, hyphenate: false)
  set par(justify: false)
  table(
    columns: n,
    align: (x, y) => if x in text-cols { left } else { right },
    stroke: (x, y) => if y == 0 { (top: 0.8pt) } else { none },
    inset: (x: 3pt, y: 2pt),
    table.header(
      ..if groups != none {
        groups.map(((title, span)) => table.cell(colspan: span, align: center, text(weight: "bold", title)))
      },
      ..header.map(h => text(weight: "bold", h)),
      table.hline(stroke: 0.5pt),
    ),
    ..body.flatten(),
    table.hline(stroke: 0.8pt),
  )
}

// A text as a listing.
#let listing-text(body, size: 7pt, breakable: true) = {
  set text(size: size)
  block(
    width: 100%, fill: luma(246), inset: 4pt, radius: 2pt, breakable: breakable,
    raw(body.trim(), block: true),
  )
}

// The text of a data file, as a listing.
#let listing(path, size: 7pt) = listing-text(read(path), size: size)

// A block of domain.pddl: from the line that starts with `start` to the
// line that closes its parenthesis (`;` comments ignored), with the
// comment lines just above it.
#let pddl-block(source, start) = {
  let lines = source.split("\n")
  let i = lines.position(l => l.trim().starts-with(start))
  let depth = 0
  let j = i
  for (n, l) in lines.slice(i).enumerate() {
    let code = l.split(";").first()
    depth += code.clusters().filter(c => c == "(").len() - code.clusters().filter(c => c == ")").len()
    j = i + n
    if depth <= 0 { break }
  }
  let k = i
  while k > 0 and lines.at(k - 1).trim().starts-with(";") { k -= 1 }
  lines.slice(k, j + 1).map(l => l.slice(calc.min(2, l.len()))).join("\n")
}

// The architecture diagram: the workspace's crates (top: the one that
// depends on the most) with their top-level modules and lines of Rust, as
// data/raw/modules.json records them.
#let architecture() = {
  let m = json(data + "raw/modules.json")
  let colours = (rgb("#dbe9f6"), rgb("#e3f1dc"), rgb("#f7e8d2"))
  let bands = ()
  for (i, c) in m.crates.enumerate() {
    let total = c.modules.map(x => x.lines).sum()
    let boxes = c.modules.map(x => box(
      stroke: 0.5pt + luma(120), radius: 2pt, inset: (x: 3pt, y: 2pt), fill: white,
      text(size: 7pt)[#raw(x.name) #text(fill: luma(90))[#x.lines]],
    ))
    bands.push(block(
      width: 100%, fill: colours.at(calc.rem(i, 3)), radius: 3pt, inset: 5pt,
      [
        #text(size: 8pt, weight: "bold")[#raw(c.name)] #text(size: 7pt)[(#c.kind, #raw(c.path + "/"), #total lines#if c.depends_on.len() > 0 [; uses #c.depends_on.map(raw).join(", ")])]
        #v(-2pt)
        #boxes.join(h(3pt))
      ],
    ))
  }
  stack(dir: ttb, spacing: 1pt, ..bands.intersperse(align(center, text(size: 8pt)[▼])))
}

// A log-scale line plot of the scaling series: `field` against the number
// of blocks, one line per configuration and number of arms.
#let scaling-plot(field, label, w: 7.6cm, h: 4.2cm) = {
  let rows = csv(data + "scaling-points.csv", row-type: dictionary)
  let xs = rows.map(r => int(r.blocks))
  let ys = rows.map(r => calc.max(float(r.at(field)), 1e-4))
  let (x0, x1) = (calc.min(..xs), calc.max(..xs))
  let lo = calc.floor(calc.log(calc.min(..ys)))
  let hi = calc.ceil(calc.log(calc.max(..ys)))
  if hi == lo { hi = lo + 1 }
  let px(x) = (x - x0) / (x1 - x0) * w
  let py(y) = h - (calc.log(calc.max(y, 1e-4)) - lo) / (hi - lo) * h
  let configs = rows.map(r => r.configuration).dedup()
  let arms = rows.map(r => r.arms).dedup()
  let colour = (rgb("#1f77b4"), rgb("#d62728"), rgb("#2ca02c"), rgb("#9467bd"))
  let dash = ("solid", "dashed", "dotted")
  box(width: w + 1.4cm, height: h + 1.5cm, inset: (left: 1.1cm, bottom: 0.8cm, top: 0.5cm), {
    place(line(start: (0pt, h), end: (w, h), stroke: 0.5pt))
    place(line(start: (0pt, 0pt), end: (0pt, h), stroke: 0.5pt))
    for e in range(lo, hi + 1) {
      let y = h - (e - lo) / (hi - lo) * h
      place(line(start: (0pt, y), end: (w, y), stroke: 0.2pt + luma(200)))
      place(dx: -1.05cm, dy: y - 4pt, box(width: 1cm, align(right, text(size: 6.5pt)[$10^#e$])))
    }
    for x in xs.dedup() {
      place(dx: px(x) - 0.5cm, dy: h + 2pt, box(width: 1cm, align(center, text(size: 6.5pt, str(x)))))
    }
    place(dx: w / 2 - 1cm, dy: h + 0.4cm, box(width: 2cm, align(center, text(size: 7pt)[blocks])))
    place(dx: -1.05cm, dy: -0.45cm, text(size: 7pt, label))
    for (ci, c) in configs.enumerate() {
      for (ai, a) in arms.enumerate() {
        let pts = rows.filter(r => r.configuration == c and r.arms == a)
          .map(r => (px(int(r.blocks)), py(float(r.at(field)))))
        let st = (paint: colour.at(calc.rem(ci, 4)), thickness: 0.8pt, dash: dash.at(calc.rem(ai, 3)))
        for k in range(1, pts.len()) {
          place(line(start: pts.at(k - 1), end: pts.at(k), stroke: st))
        }
        for p in pts {
          place(dx: p.at(0) - 1.5pt, dy: p.at(1) - 1.5pt, circle(radius: 1.5pt, fill: colour.at(calc.rem(ci, 4)), stroke: none))
        }
      }
    }
  })
}

// The legend of the scaling plots.
#let scaling-legend() = {
  let rows = csv(data + "scaling-points.csv", row-type: dictionary)
  let configs = rows.map(r => r.configuration).dedup()
  let arms = rows.map(r => r.arms).dedup()
  let colour = (rgb("#1f77b4"), rgb("#d62728"), rgb("#2ca02c"), rgb("#9467bd"))
  let dash = ("solid", "dashed", "dotted")
  set text(size: 7pt)
  configs.enumerate().map(((i, c)) => box[#box(width: 6pt, height: 6pt, fill: colour.at(calc.rem(i, 4))) #c]).join(h(8pt))
  h(12pt)
  arms.enumerate().map(((i, a)) => box[#box(baseline: -2pt, line(length: 14pt, stroke: (thickness: 0.8pt, dash: dash.at(calc.rem(i, 3))))) #a arm#if a != "1" [s]]).join(h(8pt))
}
