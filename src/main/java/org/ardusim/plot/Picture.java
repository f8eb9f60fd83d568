package org.ardusim.plot;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import javax.imageio.ImageIO;

/** Something that draws itself into an image of any size: a chart ({@link ChartPicture}) or a map ({@link MapPicture}). */
public interface Picture {
    /** The picture, {@code widthPx × heightPx}, opaque RGB. */
    BufferedImage render(int widthPx, int heightPx);

    /** Renders and writes it as a PNG file (through a temporary file beside it, so it is never half written). */
    default void writePng(Path file, int widthPx, int heightPx) throws IOException {
        writePng(render(widthPx, heightPx), file);
    }

    /** Writes an image as a PNG file, atomically replacing any file of that name. */
    static void writePng(BufferedImage image, Path file) throws IOException {
        Path tmp = file.resolveSibling(file.getFileName() + ".tmp");
        if (!ImageIO.write(image, "png", tmp.toFile())) {
            throw new IOException("no PNG writer in this JVM");
        }
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING);
    }
}
