package org.ardusim.gui.map;

import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Composite;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Stroke;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.util.HashSet;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.mission.geo.EnuPoint;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.protocol.MapDrawing;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The map: OpenStreetMap tiles (or a metric grid when they are off or unreachable), planned missions dashed,
 * flown paths thick in each UAV's colour, protocol drawings, collision circles, UAV icons with id and altitude,
 * and the scale bar, north arrow, wind arrow and tile attribution. Mouse wheel zooms around the cursor, dragging
 * pans, the "Fit all" button (or {@link #fitAllAction()}) shows everything.
 *
 * <p>It draws what a {@link MapSource} publishes: a Swing timer pulls the latest snapshot at
 * {@value #REFRESH_MS} ms intervals (at most 10 Hz) and repaints only when its version changed, so the
 * simulation never calls into Swing. Until the user zooms or pans, the view follows the content (fits it when
 * it first appears). Event thread only, like every Swing component.
 */
public class MapView extends JComponent {
    /** Snapshot poll period: at most 10 repaints a second driven by the simulation. */
    public static final int REFRESH_MS = 100;
    private static final Logger LOG = LoggerFactory.getLogger(MapView.class);
    private static final double DECIMATE_PX = 1.5;
    private static final Color BACKGROUND = new Color(0xF3F4F1);
    private static final Color GRID_MINOR = new Color(0xE2E5E0);
    private static final Color GRID_MAJOR = new Color(0xC9CEC7);
    private static final Color GRID_LABEL = new Color(0x7A8279);
    private static final Color INK = new Color(0x23272B);
    private static final Color HALO = new Color(255, 255, 255, 215);
    private static final Color COLLIDED = new Color(0xE53935);
    private static final float[] DASH = {7f, 5f};

    private MapSource source;
    private final TileSource tileSource;
    private final TileCache tiles;
    private final Timer refresh;
    private final JButton fitButton;
    private final Action fitAll;
    private MapSnapshot snapshot;
    private LocalFrame frame;
    private Viewport viewport;
    private boolean followContent = true;
    private RenderingQuality quality = RenderingQuality.RQ3;
    private boolean tilesDrawnLastPaint;
    private long lastPaintNanos;
    private final Set<MapDrawing> failedDrawings = new HashSet<>();
    private BufferedImage pathLayer;
    private Viewport layerViewport;
    private RenderingQuality layerQuality;
    private java.util.List<PlannedPath> layerPlanned;
    private GeoPoint layerOrigin;
    private final java.util.Map<Integer, PathTrack> layerDrawn = new java.util.HashMap<>();
    private long fullPathRedraws;

    // scratch buffers of the path painter (event thread only)
    private int[] xs = new int[1024];
    private int[] ys = new int[1024];

    /** A map of what {@code source} publishes, with tiles from {@code tileSource} (or the grid when disabled). */
    public MapView(MapSource source, TileSource tileSource) {
        this.source = Objects.requireNonNull(source, "source");
        this.tileSource = Objects.requireNonNull(tileSource, "tileSource");
        this.snapshot = source.latest();
        this.frame = new LocalFrame(snapshot.origin());
        this.tiles = tileSource.enabled() ? new TileCache(tileSource, this::repaint) : null;
        setOpaque(true);
        setFocusable(true);
        setPreferredSize(new Dimension(800, 600));
        setLayout(null);
        fitAll = new AbstractAction("Fit all") {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                fitAll();
            }
        };
        fitAll.putValue(Action.SHORT_DESCRIPTION, "Zoom and pan to show every UAV, path and mission");
        fitButton = new JButton(fitAll);
        fitButton.setFocusable(false);
        fitButton.putClientProperty("JButton.buttonType", "roundRect");
        add(fitButton);
        MouseAdapter mouse = new MouseHandler();
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
        refresh = new Timer(REFRESH_MS, e -> pull());
        refresh.setCoalesce(true);
    }

    // ---- public API ----------------------------------------------------------------------------------------

    /** Draws from another source from now on (e.g. the live experiment after the preview). */
    public void setSource(MapSource newSource) {
        source = Objects.requireNonNull(newSource, "source");
        pull();
    }

    /** Polls the source now (the timer does it every {@value #REFRESH_MS} ms while the map is showing). */
    public void pull() {
        MapSnapshot s = source.latest();
        if (s == snapshot && s.version() == snapshot.version()) {
            return;
        }
        boolean hadContent = hasContent(snapshot);
        if (!s.origin().equals(snapshot.origin())) {
            frame = new LocalFrame(s.origin());
        }
        snapshot = s;
        if (followContent && getWidth() > 0 && (!hadContent || viewport == null) && hasContent(s)) {
            viewport = fitViewport();
        }
        repaint();
    }

    /** The snapshot drawn now. */
    public MapSnapshot snapshot() {
        return snapshot;
    }

    /** The current view (after the first layout; before it, a fit of the content). */
    public Viewport viewport() {
        if (viewport == null) {
            viewport = fitViewport();
        }
        return viewport;
    }

    /** Shows another part of the map; the view then stops following the content. */
    public void setViewport(Viewport v) {
        viewport = Objects.requireNonNull(v, "viewport");
        followContent = false;
        repaint();
    }

    /** Zooms and pans to show every UAV, flown path and planned mission (or 200 m around the origin). */
    public void fitAll() {
        viewport = fitViewport();
        followContent = true;
        repaint();
    }

    /** The action behind the "Fit all" button, for menus and key bindings. */
    public Action fitAllAction() {
        return fitAll;
    }

    /** Zooms by {@code factor} (> 1 closer) keeping the point under screen ({@code x}, {@code y}) in place. */
    public void zoomAround(double factor, int x, int y) {
        setViewport(viewport().zoomAround(factor, x, y, getWidth(), getHeight()));
    }

    public RenderingQuality renderingQuality() {
        return quality;
    }

    /** Changes the rendering quality; applied at the next paint (at once). */
    public void setRenderingQuality(RenderingQuality q) {
        quality = Objects.requireNonNull(q, "quality");
        repaint();
    }

    public TileSource tileSource() {
        return tileSource;
    }

    /** The tile cache, when tiles are enabled. */
    public java.util.Optional<TileCache> tileCache() {
        return java.util.Optional.ofNullable(tiles);
    }

    /** Whether the last paint drew at least one tile (false: the grid is what shows). */
    public boolean tilesDrawnLastPaint() {
        return tilesDrawnLastPaint;
    }

    /** Duration of the last paint of the map, nanoseconds. */
    public long lastPaintNanos() {
        return lastPaintNanos;
    }

    /** The local point (x east, y north) under a screen point. */
    public Point2D.Double toLocal(int x, int y) {
        return viewport().toLocal(x, y, getWidth(), getHeight());
    }

    /** Stops the tile loaders; the map draws its grid afterwards. */
    public void dispose() {
        refresh.stop();
        if (tiles != null) {
            tiles.close();
        }
    }

    // ---- Swing ---------------------------------------------------------------------------------------------

    @Override
    public void addNotify() {
        super.addNotify();
        refresh.start();
    }

    @Override
    public void removeNotify() {
        refresh.stop();
        super.removeNotify();
    }

    @Override
    public void doLayout() {
        Dimension d = fitButton.getPreferredSize();
        fitButton.setBounds(getWidth() - d.width - 10, 10, d.width, d.height);
    }

    @Override
    public void setBounds(int x, int y, int width, int height) {
        boolean resized = width != getWidth() || height != getHeight();
        super.setBounds(x, y, width, height);
        if (resized && followContent && width > 0 && height > 0) {
            viewport = fitViewport();
        }
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            paintMap(g2, getWidth(), getHeight());
        } finally {
            g2.dispose();
        }
    }

    /**
     * Paints the whole map into {@code g} as {@code width × height} pixels (also for screenshots and the
     * offscreen benchmark). Event thread (or a thread that owns this map exclusively).
     */
    public void paintMap(Graphics2D g, int width, int height) {
        long t0 = System.nanoTime();
        Viewport v = viewport != null ? viewport : fitViewport(width, height);
        RenderingQualityHints.apply(g, quality);
        Font base = getFont() != null ? getFont() : new Font(Font.SANS_SERIF, Font.PLAIN, 12);
        g.setFont(base);
        g.setColor(BACKGROUND);
        g.fillRect(0, 0, width, height);
        drawGrid(g, v, width, height);
        tilesDrawnLastPaint = tiles != null && drawTiles(g, v, width, height);
        MapSnapshot s = snapshot;
        drawPathLayer(g, s, v, width, height);
        drawProtocols(g, s, v, width, height);
        drawCollisionCircles(g, s, v, width, height);
        drawUavs(g, s, v, width, height, base);
        drawNorthArrow(g, base);
        drawWind(g, s, base);
        drawScaleBar(g, v, height, base);
        drawAttribution(g, width, height, base);
        lastPaintNanos = System.nanoTime() - t0;
    }

    // ---- layers --------------------------------------------------------------------------------------------

    private void drawGrid(Graphics2D g, Viewport v, int w, int h) {
        double step = niceStep(80 / v.pixelsPerMetre());
        Point2D.Double nw = v.toLocal(0, 0, w, h);
        Point2D.Double se = v.toLocal(w, h, w, h);
        double major = step * 5;
        Stroke old = g.getStroke();
        g.setStroke(new BasicStroke(1f));
        long firstE = (long) Math.floor(nw.x / step);
        long lastE = (long) Math.ceil(se.x / step);
        long firstN = (long) Math.floor(se.y / step);
        long lastN = (long) Math.ceil(nw.y / step);
        if (lastE - firstE > 400 || lastN - firstN > 400) {
            return;
        }
        for (long i = firstE; i <= lastE; i++) {
            int x = (int) Math.round(v.screenX(i * step, w));
            g.setColor(isMultiple(i * step, major) ? GRID_MAJOR : GRID_MINOR);
            g.drawLine(x, 0, x, h);
        }
        for (long i = firstN; i <= lastN; i++) {
            int y = (int) Math.round(v.screenY(i * step, h));
            g.setColor(isMultiple(i * step, major) ? GRID_MAJOR : GRID_MINOR);
            g.drawLine(0, y, w, y);
        }
        g.setStroke(old);
        // labels on the major lines, along the top and right edges (clear of the arrows, button and scale bar)
        Font f = g.getFont().deriveFont(10f);
        g.setFont(f);
        g.setColor(GRID_LABEL);
        for (long i = firstE; i <= lastE; i++) {
            double e = i * step;
            int x = (int) v.screenX(e, w) + 3;
            if (isMultiple(e, major) && x > 60 && x < w - 170) {
                g.drawString(distanceText(e, "E", "W"), x, 14);
            }
        }
        for (long i = firstN; i <= lastN; i++) {
            double n = i * step;
            int y = (int) v.screenY(n, h) - 3;
            if (isMultiple(n, major) && y > 50 && y < h - 24) {
                String t = distanceText(n, "N", "S");
                g.drawString(t, w - g.getFontMetrics().stringWidth(t) - 6, y);
            }
        }
    }

    private boolean drawTiles(Graphics2D g, Viewport v, int w, int h) {
        double lat0 = snapshot.origin().latDeg();
        double metresPerTilePixelZ0 = 156543.03392 * Math.cos(Math.toRadians(lat0));
        int z = (int) Math.round(Math.log(metresPerTilePixelZ0 * v.pixelsPerMetre()) / Math.log(2));
        z = Math.max(0, Math.min(19, z));
        GeoPoint nw = toGeo(v.toLocal(0, 0, w, h));
        GeoPoint se = toGeo(v.toLocal(w, h, w, h));
        int n = 1 << z;
        int x0 = clampTile((int) Math.floor(TileKey.tileX(nw.lonDeg(), z)), n);
        int x1 = clampTile((int) Math.floor(TileKey.tileX(se.lonDeg(), z)), n);
        int y0 = clampTile((int) Math.floor(TileKey.tileY(nw.latDeg(), z)), n);
        int y1 = clampTile((int) Math.floor(TileKey.tileY(se.latDeg(), z)), n);
        if ((long) (x1 - x0 + 1) * (y1 - y0 + 1) > 300) {
            return false;
        }
        Set<TileKey> visible = new HashSet<>();
        boolean any = false;
        for (int x = x0; x <= x1; x++) {
            for (int y = y0; y <= y1; y++) {
                TileKey key = new TileKey(z, x, y);
                visible.add(key);
                BufferedImage img = tiles.get(key);
                if (img == null) {
                    continue;
                }
                var a = frame.toEnu(new GeoPoint(TileKey.latDeg(y, z), TileKey.lonDeg(x, z), 0));
                var b = frame.toEnu(new GeoPoint(TileKey.latDeg(y + 1, z), TileKey.lonDeg(x + 1, z), 0));
                int sx0 = (int) Math.floor(v.screenX(a.eastM(), w));
                int sy0 = (int) Math.floor(v.screenY(a.northM(), h));
                int sx1 = (int) Math.ceil(v.screenX(b.eastM(), w));
                int sy1 = (int) Math.ceil(v.screenY(b.northM(), h));
                g.drawImage(img, sx0, sy0, sx1, sy1, 0, 0, img.getWidth(), img.getHeight(), null);
                any = true;
            }
        }
        tiles.retainOnly(visible);
        if (any) {
            // wash the tiles a little so that paths and icons stand out
            Composite c = g.getComposite();
            g.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_OVER, 0.25f));
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, w, h);
            g.setComposite(c);
        }
        return any;
    }

    /**
     * Planned and flown paths, drawn into a cached transparent layer: while the view, size and quality stay the
     * same, only the points appended to each flown path since the last paint are drawn (paths only grow), so the
     * cost of a steady frame does not depend on the paths' lengths. A zoom, pan, resize or replaced path redraws
     * the layer whole.
     */
    private void drawPathLayer(Graphics2D g, MapSnapshot s, Viewport v, int w, int h) {
        boolean valid = pathLayer != null && pathLayer.getWidth() == w && pathLayer.getHeight() == h
                && v.equals(layerViewport) && quality == layerQuality && s.planned().equals(layerPlanned)
                && s.origin().equals(layerOrigin)
                && layerDrawn.keySet().equals(s.flown().keySet());
        if (valid) {
            for (var e : s.flown().entrySet()) {
                PathTrack before = layerDrawn.get(e.getKey());
                if (!extends_(e.getValue(), before)) {
                    valid = false;
                    break;
                }
            }
        }
        Graphics2D lg;
        if (!valid) {
            if (pathLayer == null || pathLayer.getWidth() != w || pathLayer.getHeight() != h) {
                pathLayer = new BufferedImage(Math.max(w, 1), Math.max(h, 1), BufferedImage.TYPE_INT_ARGB_PRE);
            }
            lg = pathLayer.createGraphics();
            lg.setComposite(AlphaComposite.Clear);
            lg.fillRect(0, 0, w, h);
            lg.setComposite(AlphaComposite.SrcOver);
            RenderingQualityHints.apply(lg, quality);
            drawPlanned(lg, s, v, w, h);
            layerDrawn.clear();
            layerViewport = v;
            layerQuality = quality;
            layerPlanned = s.planned();
            layerOrigin = s.origin();
            fullPathRedraws++;
        } else {
            lg = pathLayer.createGraphics();
            RenderingQualityHints.apply(lg, quality);
        }
        lg.setStroke(new BasicStroke(3.2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (var e : s.flown().entrySet()) {
            PathTrack before = layerDrawn.get(e.getKey());
            int from = before == null ? 0 : Math.max(0, before.size() - 1);
            if (before == null || e.getValue().size() > before.size()) {
                lg.setColor(UavPalette.color(e.getKey()));
                drawTrack(lg, e.getValue(), from, v, w, h);
            }
            layerDrawn.put(e.getKey(), e.getValue());
        }
        lg.dispose();
        g.drawImage(pathLayer, 0, 0, null);
    }

    /** Whether {@code now} is {@code before} with points appended (the same prefix). */
    private static boolean extends_(PathTrack now, PathTrack before) {
        if (before == null || now.size() < before.size()) {
            return false;
        }
        if (before.size() == 0) {
            return true;
        }
        if (now.eastArray() == before.eastArray()) {
            return true;
        }
        int last = before.size() - 1;
        return now.eastArray()[last] == before.eastArray()[last] && now.northArray()[last] == before.northArray()[last]
                && now.eastArray()[0] == before.eastArray()[0] && now.northArray()[0] == before.northArray()[0];
    }

    /** How often the path layer was redrawn whole (tests, benchmark). */
    public long fullPathRedraws() {
        return fullPathRedraws;
    }

    private void drawPlanned(Graphics2D g, MapSnapshot s, Viewport v, int w, int h) {
        Stroke dashed = new BasicStroke(1.8f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 10f, DASH, 0f);
        g.setStroke(dashed);
        for (PlannedPath p : s.planned()) {
            Color c = UavPalette.color(p.uavId());
            g.setColor(c);
            drawTrack(g, p.path(), 0, v, w, h);
            // waypoint dots
            PathTrack t = p.path();
            for (int i = 0; i < t.size(); i++) {
                int x = (int) Math.round(v.screenX(t.eastArray()[i], w));
                int y = (int) Math.round(v.screenY(t.northArray()[i], h));
                if (x >= -5 && y >= -5 && x <= w + 5 && y <= h + 5) {
                    g.fillOval(x - 3, y - 3, 6, 6);
                }
            }
        }
    }

    /** Draws a track decimated by screen distance: points closer than 1.5 px to the last drawn are skipped. */
    private void drawTrack(Graphics2D g, PathTrack t, int from, Viewport v, int w, int h) {
        int n = t.size();
        if (n - from < 2) {
            return;
        }
        // a path wholly off screen costs nothing (zoomed in on a few UAVs of many)
        double margin = 8 / v.pixelsPerMetre();
        Point2D.Double topLeft = v.toLocal(0, 0, w, h);
        Point2D.Double bottomRight = v.toLocal(w, h, w, h);
        if (t.maxEastM() < topLeft.x - margin || t.minEastM() > bottomRight.x + margin
                || t.maxNorthM() < bottomRight.y - margin || t.minNorthM() > topLeft.y + margin) {
            return;
        }
        double[] e = t.eastArray();
        double[] no = t.northArray();
        boolean subPixel = quality.compareTo(RenderingQuality.RQ3) >= 0;
        Path2D.Float path = subPixel ? new Path2D.Float(Path2D.WIND_NON_ZERO, Math.min(n - from, 1024)) : null;
        int count = 0;
        double lastX = Double.NaN;
        double lastY = Double.NaN;
        for (int i = from; i < n; i++) {
            double x = v.screenX(e[i], w);
            double y = v.screenY(no[i], h);
            if (i > from && i < n - 1 && Math.abs(x - lastX) < DECIMATE_PX && Math.abs(y - lastY) < DECIMATE_PX) {
                continue;
            }
            lastX = x;
            lastY = y;
            if (subPixel) {
                if (count == 0) {
                    path.moveTo(x, y);
                } else {
                    path.lineTo(x, y);
                }
            } else {
                if (count == xs.length) {
                    xs = java.util.Arrays.copyOf(xs, count * 2);
                    ys = java.util.Arrays.copyOf(ys, count * 2);
                }
                xs[count] = (int) Math.round(Math.max(-1e6, Math.min(1e6, x)));
                ys[count] = (int) Math.round(Math.max(-1e6, Math.min(1e6, y)));
            }
            count++;
        }
        if (subPixel) {
            g.draw(path);
        } else {
            g.drawPolyline(xs, ys, count);
        }
    }

    private void drawProtocols(Graphics2D g, MapSnapshot s, Viewport v, int w, int h) {
        if (s.drawings().isEmpty()) {
            return;
        }
        Pen pen = new Pen(g, v, w, h, frame);
        for (MapDrawing d : s.drawings()) {
            Graphics2D gd = (Graphics2D) g.create();
            try {
                pen.g = gd;
                d.draw(pen);
            } catch (RuntimeException ex) {
                if (failedDrawings.add(d)) {
                    LOG.warn("a protocol map drawing failed and is skipped: {}", ex.toString());
                }
            } finally {
                gd.dispose();
            }
        }
    }

    private void drawCollisionCircles(Graphics2D g, MapSnapshot s, Viewport v, int w, int h) {
        double r = s.collisionRadiusM();
        if (!(r > 0)) {
            return;
        }
        double rp = r * v.pixelsPerMetre();
        if (rp < 2) {
            return;
        }
        g.setStroke(new BasicStroke(1.2f));
        for (UavSnapshot u : s.uavs()) {
            double x = v.screenX(u.eastM(), w);
            double y = v.screenY(u.northM(), h);
            Ellipse2D.Double c = new Ellipse2D.Double(x - rp, y - rp, 2 * rp, 2 * rp);
            Color col = u.collided() ? COLLIDED : UavPalette.color(u.id());
            g.setColor(new Color(col.getRed(), col.getGreen(), col.getBlue(), u.collided() ? 90 : 40));
            g.fill(c);
            g.setColor(col);
            g.draw(c);
        }
    }

    private void drawUavs(Graphics2D g, MapSnapshot s, Viewport v, int w, int h, Font base) {
        Font labelFont = base.deriveFont(Font.BOLD, 11f);
        g.setFont(labelFont);
        FontMetrics fm = g.getFontMetrics();
        boolean labels = s.uavs().size() <= 150 || v.pixelsPerMetre() > 0.5;
        Path2D.Float arrow = new Path2D.Float();
        arrow.moveTo(0, -11);
        arrow.lineTo(7.5, 8);
        arrow.lineTo(0, 4);
        arrow.lineTo(-7.5, 8);
        arrow.closePath();
        Stroke outline = new BasicStroke(1.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        AffineTransform base0 = g.getTransform();
        for (UavSnapshot u : s.uavs()) {
            double x = v.screenX(u.eastM(), w);
            double y = v.screenY(u.northM(), h);
            if (x < -40 || y < -40 || x > w + 120 || y > h + 40) {
                continue;
            }
            g.translate(x, y);
            g.rotate(Math.toRadians(u.headingDeg()));
            g.setColor(u.collided() ? COLLIDED : UavPalette.color(u.id()));
            g.fill(arrow);
            g.setStroke(outline);
            g.setColor(Color.WHITE);
            g.draw(arrow);
            g.setTransform(base0);
            if (labels) {
                String text = u.id() + "  " + Math.round(u.altM()) + " m";
                int tw = fm.stringWidth(text);
                float lx = (float) x + 12;
                float ly = (float) y - 8;
                g.setColor(HALO);
                g.fill(new RoundRectangle2D.Float(lx - 3, ly - fm.getAscent(), tw + 6, fm.getHeight(), 6, 6));
                g.setColor(INK);
                g.drawString(text, lx, ly - fm.getAscent() + fm.getLeading() / 2f + fm.getAscent());
            }
        }
        g.setFont(base);
    }

    private void drawNorthArrow(Graphics2D g, Font base) {
        int cx = 30;
        int cy = 36;
        g.setColor(HALO);
        g.fillOval(cx - 20, cy - 20, 40, 40);
        Path2D.Float up = new Path2D.Float();
        up.moveTo(cx, cy - 15);
        up.lineTo(cx + 7, cy + 8);
        up.lineTo(cx, cy + 3);
        up.lineTo(cx - 7, cy + 8);
        up.closePath();
        g.setColor(INK);
        g.fill(up);
        g.setFont(base.deriveFont(Font.BOLD, 10f));
        FontMetrics fm = g.getFontMetrics();
        g.drawString("N", cx - fm.stringWidth("N") / 2f, cy + 19);
        g.setFont(base);
    }

    private void drawWind(Graphics2D g, MapSnapshot s, Font base) {
        MapSnapshot.Wind wind = s.wind();
        if (!(wind.speedMps() > 0)) {
            return;
        }
        int cx = 30;
        int cy = 96;
        g.setColor(HALO);
        g.fillOval(cx - 20, cy - 20, 40, 40);
        AffineTransform t = g.getTransform();
        g.translate(cx, cy);
        g.rotate(Math.toRadians(wind.fromDeg() + 180)); // points where the wind blows to
        g.setColor(new Color(0x1565C0));
        g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.drawLine(0, 13, 0, -9);
        Path2D.Float head = new Path2D.Float();
        head.moveTo(0, -15);
        head.lineTo(6, -6);
        head.lineTo(-6, -6);
        head.closePath();
        g.fill(head);
        g.setTransform(t);
        g.setFont(base.deriveFont(10f));
        String text = String.format(Locale.ROOT, "%.1f m/s from %.0f°", wind.speedMps(), wind.fromDeg());
        FontMetrics fm = g.getFontMetrics();
        g.setColor(HALO);
        g.fillRoundRect(cx - 20, cy + 22, fm.stringWidth(text) + 8, fm.getHeight(), 6, 6);
        g.setColor(INK);
        g.drawString(text, cx - 16, cy + 22 + fm.getAscent());
        g.setFont(base);
    }

    private void drawScaleBar(Graphics2D g, Viewport v, int h, Font base) {
        double metres = niceStep(120 / v.pixelsPerMetre());
        while (metres * v.pixelsPerMetre() > 160) {
            metres /= 2;
        }
        int px = (int) Math.round(metres * v.pixelsPerMetre());
        int x = 14;
        int y = h - 18;
        g.setFont(base.deriveFont(11f));
        FontMetrics fm = g.getFontMetrics();
        String text = metres >= 1000 ? fmt(metres / 1000) + " km" : fmt(metres) + " m";
        g.setColor(HALO);
        g.fillRoundRect(x - 6, y - fm.getAscent() - 8, Math.max(px, fm.stringWidth(text)) + 12,
                fm.getAscent() + 16, 6, 6);
        g.setColor(INK);
        g.setStroke(new BasicStroke(2f));
        g.drawLine(x, y, x + px, y);
        g.drawLine(x, y - 5, x, y + 3);
        g.drawLine(x + px, y - 5, x + px, y + 3);
        g.drawString(text, x + (px - fm.stringWidth(text)) / 2f, y - 6);
        g.setFont(base);
    }

    private void drawAttribution(Graphics2D g, int w, int h, Font base) {
        String text = tilesDrawnLastPaint ? tileSource.attribution()
                : tiles != null && tiles.offline() ? "Map tiles unreachable: metric grid" : "";
        if (text.isEmpty()) {
            return;
        }
        g.setFont(base.deriveFont(10f));
        FontMetrics fm = g.getFontMetrics();
        int tw = fm.stringWidth(text);
        g.setColor(HALO);
        g.fillRect(w - tw - 10, h - fm.getHeight() - 2, tw + 10, fm.getHeight() + 2);
        g.setColor(INK);
        g.drawString(text, w - tw - 5, h - fm.getDescent() - 2);
        g.setFont(base);
    }

    // ---- helpers -------------------------------------------------------------------------------------------

    private Viewport fitViewport() {
        return fitViewport(Math.max(getWidth(), 1), Math.max(getHeight(), 1));
    }

    private Viewport fitViewport(int w, int h) {
        MapSnapshot s = snapshot;
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (UavSnapshot u : s.uavs()) {
            extend(box, u.eastM(), u.northM());
        }
        for (PlannedPath p : s.planned()) {
            extend(box, p.path());
        }
        for (PathTrack t : s.flown().values()) {
            extend(box, t);
        }
        if (box[0] > box[2]) {
            box = new double[] {-100, -100, 100, 100};
        }
        int margin = Math.max(20, Math.min(60, Math.min(w, h) / 10));
        return Viewport.fit(box[0], box[1], box[2], box[3], w, h, margin);
    }

    private static void extend(double[] box, PathTrack t) {
        if (t.size() > 0) {
            extend(box, t.minEastM(), t.minNorthM());
            extend(box, t.maxEastM(), t.maxNorthM());
        }
    }

    private static void extend(double[] box, double e, double n) {
        box[0] = Math.min(box[0], e);
        box[1] = Math.min(box[1], n);
        box[2] = Math.max(box[2], e);
        box[3] = Math.max(box[3], n);
    }

    private static boolean hasContent(MapSnapshot s) {
        return !s.uavs().isEmpty() || !s.planned().isEmpty() || !s.flown().isEmpty();
    }

    private GeoPoint toGeo(Point2D.Double local) {
        return frame.toGeo(local.x, local.y, 0);
    }

    private static int clampTile(int t, int n) {
        return Math.max(0, Math.min(n - 1, t));
    }

    /** The smallest of 1, 2, 5 × 10^k not below {@code atLeast}. */
    static double niceStep(double atLeast) {
        double p = Math.pow(10, Math.floor(Math.log10(atLeast)));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * p >= atLeast) {
                return m * p;
            }
        }
        return 10 * p;
    }

    private static boolean isMultiple(double value, double step) {
        double r = Math.abs(value / step - Math.rint(value / step));
        return r < 1e-6;
    }

    private static String distanceText(double m, String pos, String neg) {
        if (Math.abs(m) < 1e-9) {
            return "0";
        }
        String dir = m > 0 ? pos : neg;
        double a = Math.abs(m);
        return (a >= 1000 ? fmt(a / 1000) + " km " : fmt(a) + " m ") + dir;
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : String.format(Locale.ROOT, "%.1f", v);
    }

    // ---- interaction ---------------------------------------------------------------------------------------

    private final class MouseHandler extends MouseAdapter {
        private Point2D.Double dragFrom;

        @Override
        public void mousePressed(MouseEvent e) {
            if (SwingUtilities.isLeftMouseButton(e) || SwingUtilities.isMiddleMouseButton(e)) {
                dragFrom = new Point2D.Double(e.getX(), e.getY());
                setCursor(Cursor.getPredefinedCursor(Cursor.MOVE_CURSOR));
                requestFocusInWindow();
            }
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (dragFrom == null) {
                return;
            }
            setViewport(viewport().pannedBy(e.getX() - dragFrom.x, e.getY() - dragFrom.y));
            dragFrom = new Point2D.Double(e.getX(), e.getY());
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            dragFrom = null;
            setCursor(Cursor.getDefaultCursor());
        }

        @Override
        public void mouseClicked(MouseEvent e) {
            if (e.getClickCount() == 2 && SwingUtilities.isLeftMouseButton(e)) {
                zoomAround(2, e.getX(), e.getY());
            }
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            double rotation = e.getPreciseWheelRotation();
            zoomAround(Math.pow(1.25, -rotation), e.getX(), e.getY());
        }
    }

    /** The canvas handed to protocol drawings: WGS84 degrees projected through the map's local frame. */
    private static final class Pen implements MapDrawing.MapCanvas {
        Graphics2D g;
        private final Viewport v;
        private final int w;
        private final int h;
        private final LocalFrame frame;

        Pen(Graphics2D g, Viewport v, int w, int h, LocalFrame frame) {
            this.g = g;
            this.v = v;
            this.w = w;
            this.h = h;
            this.frame = frame;
        }

        private EnuPoint local(double latDeg, double lonDeg) {
            return frame.toEnu(new GeoPoint(latDeg, lonDeg, 0));
        }

        @Override
        public void line(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg, int rgb, float widthPx) {
            EnuPoint a = local(lat1Deg, lon1Deg);
            EnuPoint b = local(lat2Deg, lon2Deg);
            g.setColor(new Color(rgb));
            g.setStroke(new BasicStroke(widthPx, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(new java.awt.geom.Line2D.Double(v.screenX(a.eastM(), w), v.screenY(a.northM(), h),
                    v.screenX(b.eastM(), w), v.screenY(b.northM(), h)));
        }

        @Override
        public void circle(double latDeg, double lonDeg, double radiusM, int rgb) {
            EnuPoint c = local(latDeg, lonDeg);
            g.setColor(new Color(rgb));
            g.setStroke(new BasicStroke(1.5f));
            double r = radiusM * v.pixelsPerMetre();
            g.draw(new Ellipse2D.Double(v.screenX(c.eastM(), w) - r, v.screenY(c.northM(), h) - r, 2 * r, 2 * r));
        }

        @Override
        public void text(double latDeg, double lonDeg, String text, int rgb) {
            EnuPoint p = local(latDeg, lonDeg);
            g.setColor(new Color(rgb));
            g.drawString(text, (float) v.screenX(p.eastM(), w) + 4, (float) v.screenY(p.northM(), h) + 4);
        }
    }
}
