package org.ardusim.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.util.Locale;
import javax.swing.JComponent;
import javax.swing.UIManager;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.map.RenderingQualityHints;

/**
 * A compass showing the configured wind: the arrow points where the wind blows to (ArduPilot's SIM_WIND_DIR is
 * where it blows from), its length grows with the speed; "calm" at 0 m/s.
 */
final class WindPreview extends JComponent {
    private double speedMps;
    private double fromDeg;

    WindPreview() {
        setPreferredSize(new Dimension(180, 196));
        setName("wind.preview");
    }

    void setWind(double speed, double from) {
        speedMps = speed;
        fromDeg = from;
        repaint();
    }

    double fromDeg() {
        return fromDeg;
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        RenderingQualityHints.apply(g, RenderingQuality.RQ4);
        int size = Math.min(getWidth(), getHeight() - 18) - 30;
        int cx = getWidth() / 2;
        int cy = (getHeight() - 18) / 2;
        int r = size / 2;
        Color fg = UIManager.getColor("Label.foreground");
        Color dim = UIManager.getColor("Label.disabledForeground");
        g.setColor(UIManager.getColor("TextField.background"));
        g.fillOval(cx - r, cy - r, 2 * r, 2 * r);
        g.setColor(dim != null ? dim : Color.GRAY);
        g.setStroke(new BasicStroke(1.2f));
        g.drawOval(cx - r, cy - r, 2 * r, 2 * r);
        g.setFont(getFont().deriveFont(Font.BOLD, 11f));
        FontMetrics fm = g.getFontMetrics();
        String[] names = {"N", "E", "S", "W"};
        for (int i = 0; i < 4; i++) {
            double a = Math.toRadians(i * 90);
            int tx = (int) (cx + Math.sin(a) * (r + 8)) - fm.stringWidth(names[i]) / 2;
            int ty = (int) (cy - Math.cos(a) * (r + 8)) + fm.getAscent() / 2 - 1;
            g.setColor(fg != null ? fg : Color.BLACK);
            g.drawString(names[i], tx, ty);
        }
        if (speedMps > 0) {
            double len = r * (0.45 + 0.5 * Math.min(1, speedMps / 20));
            g.rotate(Math.toRadians(fromDeg + 180), cx, cy);
            g.setColor(new Color(0x1E88E5));
            g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.drawLine(cx, (int) (cy + len), cx, (int) (cy - len + 10));
            Path2D.Double head = new Path2D.Double();
            head.moveTo(cx, cy - len);
            head.lineTo(cx + 8, cy - len + 13);
            head.lineTo(cx - 8, cy - len + 13);
            head.closePath();
            g.fill(head);
            g.rotate(-Math.toRadians(fromDeg + 180), cx, cy);
        }
        g.setFont(getFont().deriveFont(11f));
        fm = g.getFontMetrics();
        String t = speedMps > 0 ? String.format(Locale.ROOT, "%.1f m/s from %.0f°", speedMps, fromDeg) : "calm";
        g.setColor(fg != null ? fg : Color.BLACK);
        g.drawString(t, cx - fm.stringWidth(t) / 2, getHeight() - 2);
        g.dispose();
    }
}
