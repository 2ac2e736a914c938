package lagrange.web;

import java.io.File;
import java.net.URL;
import java.nio.file.Path;
import org.teavm.model.AccessLevel;
import org.teavm.model.ClassHolder;
import org.teavm.model.ClassHolderTransformer;
import org.teavm.model.ClassHolderTransformerContext;
import org.teavm.model.MethodDescriptor;
import org.teavm.model.MethodHolder;
import org.teavm.model.emit.ProgramEmitter;
import org.teavm.vm.spi.TeaVMHost;
import org.teavm.vm.spi.TeaVMPlugin;

/**
 * What the program's shared code calls that TeaVM's class library (0.16) lacks, given here its
 * meaning in a page, so that the same code runs in both (TeaVM loads this plugin while it
 * compiles, from META-INF/services; on the JVM nothing loads it):
 * <ul>
 * <li>{@code File.toPath()}: the path of the file in the page's in-memory file system, made
 *     absolute (TeaVM's {@code Path.normalize} fails on a relative one), which TeaVM's
 *     {@code java.nio.file} reads as {@code java.io} does (FileText reads by it);
 * <li>{@code Class.getResource(name)}: null, as for a resource that is not there. A page has no
 *     resources by URL: its data/ is the page's own (bundled, then unpacked), so DataFiles finds no
 *     built-in copy to fall back on, as the desktop run from unbuilt sources finds none.
 * </ul>
 */
public final class BrowserClassLibrary implements TeaVMPlugin {

    private static final MethodDescriptor TO_PATH = new MethodDescriptor("toPath", Path.class);
    private static final MethodDescriptor GET_RESOURCE = new MethodDescriptor("getResource", String.class, URL.class);

    @Override
    public void install(TeaVMHost host) {
        host.add(new Additions());
    }

    /** Adds the two methods where the class library has none of that name and type. */
    private static final class Additions implements ClassHolderTransformer {

        @Override
        public void transformClass(ClassHolder cls, ClassHolderTransformerContext context) {
            if (cls.getName().equals(File.class.getName()) && cls.getMethod(TO_PATH) == null) {
                MethodHolder toPath = added(cls, TO_PATH);
                ProgramEmitter pe = ProgramEmitter.create(toPath, context.getHierarchy());
                pe.invoke(Path.class, "of", Path.class,
                        pe.var(0, File.class).invokeVirtual("getAbsolutePath", String.class), pe.constructArray(String.class, 0))
                        .returnValue();
            } else if (cls.getName().equals(Class.class.getName()) && cls.getMethod(GET_RESOURCE) == null) {
                MethodHolder getResource = added(cls, GET_RESOURCE);
                ProgramEmitter.create(getResource, context.getHierarchy()).constantNull(URL.class).returnValue();
            }
        }

        private static MethodHolder added(ClassHolder cls, MethodDescriptor descriptor) {
            MethodHolder method = new MethodHolder(descriptor);
            method.setLevel(AccessLevel.PUBLIC);
            cls.addMethod(method);
            return method;
        }
    }
}
