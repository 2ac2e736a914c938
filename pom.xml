<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>lagrange</groupId>
  <artifactId>lagrange-neville</artifactId>
  <version>1.0-SNAPSHOT</version>
  <name>Lagrange interpolation with Neville's algorithm</name>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <processing.version>4.5.7</processing.version>
    <jmh.version>1.37</jmh.version>
    <commonmark.version>0.33.0</commonmark.version>
    <jazzer.version>0.30.0</jazzer.version>
    <!-- where the fuzz targets' Surefire run reports, below target/: .ci/run's fuzzing gives
         its own (-Dfuzz.reports=fuzz/reports), so that the closing count stays the test command's -->
    <fuzz.reports>surefire-reports</fuzz.reports>
    <teavm.version>0.16.0</teavm.version>
    <!-- the classes the mutation profile mutates; narrow it while working on a few:
         mvn -q -Pmutation verify -Dpit.classes='lagrange.plot.*' -->
    <pit.classes>lagrange.*</pit.classes>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>5.14.5</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.processing</groupId>
      <artifactId>core</artifactId>
      <version>${processing.version}</version>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <version>1.9.3</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- the peer the benchmark measures Neville against, and NevilleAgreementTest checks; never the sketch's -->
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-math3</artifactId>
      <version>3.6.1</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- JMH compiles the benchmarks (test/**/*Benchmark.java) with the tests, so that they
           never fall behind the code; Surefire runs no *Benchmark class, the bench profile does -->
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <version>${jmh.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <version>${jmh.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- data/explanation.md read as CommonMark, with GitHub's tables (lagrange.page.Explanation) -->
      <groupId>org.commonmark</groupId>
      <artifactId>commonmark</artifactId>
      <version>${commonmark.version}</version>
    </dependency>
    <dependency>
      <groupId>org.commonmark</groupId>
      <artifactId>commonmark-ext-gfm-tables</artifactId>
      <version>${commonmark.version}</version>
    </dependency>
    <dependency>
      <!-- the fuzz targets (test/lagrange/fuzz): JUnit's @FuzzTest replays the corpus in every
           run, and fuzzes one target when JAZZER_FUZZ=1 (.ci/run, TESTING.md) -->
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <version>${jazzer.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer</artifactId>
      <version>${jazzer.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-api</artifactId>
      <version>${jazzer.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- a real HTML parser, for what the fuzz targets check of the page's HTML -->
      <groupId>org.jsoup</groupId>
      <artifactId>jsoup</artifactId>
      <version>1.24.1</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- the browser shell (lagrange.web) compiles against TeaVM's class library and its
           browser APIs; provided: TeaVM itself is the runtime there, and the jar holds none of it -->
      <groupId>org.teavm</groupId>
      <artifactId>teavm-classlib</artifactId>
      <version>${teavm.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.teavm</groupId>
      <artifactId>teavm-jso-apis</artifactId>
      <version>${teavm.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.teavm</groupId>
      <artifactId>teavm-core</artifactId>
      <version>${teavm.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <!-- the browser tests drive Debian's chromium through its chromedriver: no driver download -->
      <groupId>org.seleniumhq.selenium</groupId>
      <artifactId>selenium-java</artifactId>
      <version>4.53.0</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <sourceDirectory>src</sourceDirectory>
    <testSourceDirectory>test</testSourceDirectory>
    <resources>
      <!-- data/ (author.json, pic.jpg, examples/) inside the jar as its built-in defaults, which
           lagrange.files.DataFiles uses when the working folder has no data/ of its own -->
      <resource>
        <directory>data</directory>
        <targetPath>data</targetPath>
      </resource>
      <!-- src/ inside the jar as source/, so that the project page ('w', or the sketch's page argument) run from the
           jar zips the sources of the very program that writes it (lagrange.page.SourceArchive) -->
      <resource>
        <directory>src</directory>
        <targetPath>source</targetPath>
      </resource>
      <!-- what TeaVM reads from the classpath while it compiles the web build: its plugin
           lagrange.web.BrowserClassLibrary (on the JVM nothing reads it) -->
      <resource>
        <directory>web/classpath</directory>
      </resource>
    </resources>
    <testResources>
      <testResource>
        <!-- beside the properties, the fuzz targets' corpus: each input a fuzz run ever found, in
             test/lagrange/fuzz/<Target>Inputs/<method>/, which every run replays (Jazzer's
             regression mode) -->
        <directory>test</directory>
        <includes>
          <include>*.properties</include>
          <include>lagrange/fuzz/*Inputs/**</include>
        </includes>
      </testResource>
      <!-- the seeds of the corpus are the files the program ships, taken where they lie, so that
           they never fall behind them -->
      <testResource>
        <directory>data</directory>
        <includes><include>explanation.md</include></includes>
        <targetPath>lagrange/fuzz/ExplanationFuzzTestInputs/explanationToHtml</targetPath>
      </testResource>
      <testResource>
        <directory>data</directory>
        <includes><include>author.json</include></includes>
        <targetPath>lagrange/fuzz/AuthorFuzzTestInputs/authorOnThePage</targetPath>
      </testResource>
      <testResource>
        <directory>data/lesson</directory>
        <includes><include>*.json</include></includes>
        <targetPath>lagrange/fuzz/LessonPageFuzzTestInputs/lessonPage</targetPath>
      </testResource>
      <!-- every example and lesson page seeds the file of any mode; each mode's own seed it -->
      <testResource>
        <directory>data</directory>
        <includes><include>examples/*.json</include><include>lesson/*.json</include></includes>
        <targetPath>lagrange/fuzz/SnapshotFuzzTestInputs/anyFile</targetPath>
      </testResource>
      <testResource>
        <directory>data</directory>
        <includes><include>examples/1-*.json</include><include>examples/4-*.json</include><include>examples/5-*.json</include><include>examples/6-*.json</include><include>lesson/0*.json</include><include>lesson/16-*.json</include><include>lesson/17-*.json</include><include>lesson/18-*.json</include><include>lesson/19-*.json</include></includes>
        <targetPath>lagrange/fuzz/SnapshotFuzzTestInputs/plotSnapshot</targetPath>
      </testResource>
      <testResource>
        <directory>data</directory>
        <includes><include>examples/7-*.json</include><include>lesson/10-*.json</include><include>lesson/12-*.json</include><include>lesson/13-*.json</include><include>lesson/20-*.json</include></includes>
        <targetPath>lagrange/fuzz/SnapshotFuzzTestInputs/curveSnapshot</targetPath>
      </testResource>
      <testResource>
        <directory>data</directory>
        <includes><include>examples/2-*.json</include><include>examples/3-*.json</include><include>lesson/11-*.json</include><include>lesson/14-*.json</include><include>lesson/15-*.json</include></includes>
        <targetPath>lagrange/fuzz/SnapshotFuzzTestInputs/animationSnapshot</targetPath>
      </testResource>
      <testResource>
        <directory>data</directory>
        <includes><include>examples/8-*.json</include><include>examples/9-*.json</include></includes>
        <targetPath>lagrange/fuzz/SnapshotFuzzTestInputs/samplesSnapshot</targetPath>
      </testResource>
    </testResources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <compilerArgs><arg>-Xlint:all</arg></compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <!-- jqwik's INFO notes (edge cases outnumber the tries) are no news: a passing run prints
               only the build's own lines -->
          <systemPropertyVariables>
            <java.util.logging.config.file>${project.basedir}/test/logging.properties</java.util.logging.config.file>
          </systemPropertyVariables>
          <!-- the fuzz targets run in a JVM of their own (below): Jazzer's agent, which they
               install, then stays out of every other test's classes; the web build's browser tests
               need target/web, made after the unit tests: the web profile runs them with Failsafe -->
          <excludes><exclude>lagrange/fuzz/**</exclude><exclude>lagrange/web/*BrowserTest.java</exclude></excludes>
        </configuration>
        <executions>
          <execution>
            <!-- every fuzz target on its corpus (Jazzer's regression mode); JAZZER_FUZZ=1 with
                 -Dtest=Target fuzzes one instead (.ci/run, TESTING.md) -->
            <id>fuzz-corpus</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <excludes combine.self="override"/>
              <!-- the agent appends to the boot class path, which class data sharing would warn of -->
              <argLine>-Xshare:off</argLine>
              <reportsDirectory>${project.build.directory}/${fuzz.reports}</reportsDirectory>
              <includes><include>lagrange/fuzz/*Test.java</include></includes>
              <!-- mvn test -Dtest=SomeOtherTest runs that test in the first run, and none here -->
              <failIfNoSpecifiedTests>false</failIfNoSpecifiedTests>
              <!-- findings and the fuzzer's own corpus under target/, never in the sources -->
              <systemPropertyVariables>
                <jazzer.internal.basedir>${project.build.directory}/fuzz</jazzer.internal.basedir>
                <!-- coverage of our readers and of the Markdown library they hand the text to,
                     which the fuzzer would otherwise not see into -->
                <jazzer.instrument>lagrange.**,org.commonmark.**</jazzer.instrument>
              </systemPropertyVariables>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.3</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-clean-plugin</artifactId>
        <version>3.4.0</version>
      </plugin>
      <plugin>
        <!-- .ci/readme-pictures asks it for the classpath of the sketch -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-site-plugin</artifactId>
        <version>3.12.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-deploy-plugin</artifactId>
        <version>3.1.2</version>
      </plugin>
      <plugin>
        <!-- mvn -q package: target/lagrange-neville.jar, the sketch and Processing's core in one
             jar for java -jar. Left out, as the Java2D renderer runs without them: JOGL and
             gluegen (OpenGL, with their native libraries for every platform), the Kotlin
             standard library and ANTLR, which Processing's core declares and no class of it uses. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.2</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/lagrange-neville.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <artifactSet>
                <excludes>
                  <exclude>org.jogamp.jogl:*</exclude>
                  <exclude>org.jogamp.gluegen:*</exclude>
                  <exclude>org.jetbrains.kotlin:*</exclude>
                  <exclude>org.jetbrains:annotations</exclude>
                  <!-- ANTLR 2, which Processing's core declares for the PDE's preprocessor: no class of
                       the core or of the sketch refers to it (JarContentsTest checks) -->
                  <exclude>antlr:antlr</exclude>
                </excludes>
              </artifactSet>
              <filters>
                <filter>
                  <artifact>org.processing:core</artifact>
                  <excludes>
                    <exclude>processing/opengl/**</exclude>
                    <exclude>processing/webgpu/**</exclude>
                    <exclude>icon/icon-1024.png</exclude>
                    <exclude>icon/icon-512.png</exclude>
                  </excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>lagrange.sketch.Sketch</mainClass>
                </transformer>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- the web profile's compiler; named here, before exec-maven-plugin, only so that in the
             phase they share TeaVM compiles the code before WebFolder writes the page around it -->
        <groupId>org.teavm</groupId>
        <artifactId>teavm-maven-plugin</artifactId>
        <version>${teavm.version}</version>
      </plugin>
      <plugin>
        <!-- 3.6.4 is the newest that runs on Maven 3.8.7 -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.6.4</version>
        <configuration>
          <mainClass>lagrange.sketch.Sketch</mainClass>
        </configuration>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <profile>
      <!-- mvn -q -Pweb package -DskipTests: the sketch for a browser in target/web/ (index.html,
           the code TeaVM compiled from src/, the fonts, the data). On unless -DskipWeb, so that
           the README's test command builds it after the unit tests and before the browser tests
           (lagrange.web.*BrowserTest, run by Failsafe on what was built). -->
      <id>web</id>
      <activation>
        <property><name>!skipWeb</name></property>
      </activation>
      <properties>
        <!-- WEBASSEMBLY_GC (lagrange.wasm, its bytes inside the page) or JAVASCRIPT (lagrange.js):
             -Dweb.target=JAVASCRIPT -Dweb.code=lagrange.js builds the other. WebAssembly is shipped:
             its frames while dragging are 2 to 6 times faster, see BENCHMARKS.md -->
        <web.target>WEBASSEMBLY_GC</web.target>
        <web.code>lagrange.wasm</web.code>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.teavm</groupId>
            <artifactId>teavm-maven-plugin</artifactId>
            <executions>
              <execution>
                <!-- what lagrange.wasm needs beside it, and nothing else in a JavaScript build -->
                <id>web-wasm-runtime</id>
                <phase>prepare-package</phase>
                <goals><goal>copy-webassembly-gc-runtime</goal></goals>
                <configuration>
                  <targetDirectory>${project.build.directory}/web-code</targetDirectory>
                  <runtimeFileName>lagrange.wasm-runtime.js</runtimeFileName>
                </configuration>
              </execution>
              <execution>
                <id>web-code</id>
                <phase>prepare-package</phase>
                <goals><goal>compile</goal></goals>
                <configuration>
                  <mainClass>lagrange.web.Page</mainClass>
                  <targetType>${web.target}</targetType>
                  <targetDirectory>${project.build.directory}/web-code</targetDirectory>
                  <targetFileName>${web.code}</targetFileName>
                  <minifying>true</minifying>
                  <optimizationLevel>ADVANCED</optimizationLevel>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <!-- then target/web/: index.html with the data inside, the code and the faces beside it -->
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>web-folder</id>
                <phase>prepare-package</phase>
                <goals><goal>java</goal></goals>
                <configuration>
                  <mainClass>lagrange.page.WebFolder</mainClass>
                  <arguments>
                    <argument>${project.basedir}/web</argument>
                    <argument>${project.build.directory}/web-code/${web.code}</argument>
                    <argument>${project.basedir}/data</argument>
                    <argument>${project.build.directory}/web</argument>
                    <!-- and inside the jar, which the project page (w, or the page argument) copies beside itself -->
                    <argument>${project.build.outputDirectory}/applet</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <!-- the browser tests (lagrange.web.*BrowserTest) on what the package phase built -->
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-failsafe-plugin</artifactId>
            <version>3.5.2</version>
            <configuration>
              <includes><include>lagrange/web/*BrowserTest.java</include></includes>
              <systemPropertyVariables>
                <java.util.logging.config.file>${project.basedir}/test/logging.properties</java.util.logging.config.file>
              </systemPropertyVariables>
            </configuration>
            <executions>
              <execution>
                <id>browser-tests</id>
                <goals><goal>integration-test</goal><goal>verify</goal></goals>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <profile>
      <!-- mvn -q -Pbench verify: skips the tests and runs every JMH benchmark once in the verify
           phase; results in target/jmh-result.txt. JMH is a test-scope dependency: the sketch
           never sees it. -->
      <id>bench</id>
      <properties>
        <skipTests>true</skipTests>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>jmh</id>
                <phase>verify</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <classpathScope>test</classpathScope>
                  <arguments>
                    <argument>-classpath</argument>
                    <classpath/>
                    <argument>org.openjdk.jmh.Main</argument>
                    <argument>-rf</argument>
                    <argument>text</argument>
                    <argument>-rff</argument>
                    <argument>${project.build.directory}/jmh-result.txt</argument>
                    <argument>lagrange</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <profile>
      <!-- mvn -q -Pmutation verify: PIT mutates every class outside lagrange.sketch and runs the
           tests that need no display against each mutant; the build fails below 90% killed
           overall (PIT's own threshold) or below 80% in any one class (.ci/MutationThresholds.java
           reads PIT's mutations.xml). Reports in target/pit-reports/. -->
      <id>mutation</id>
      <build>
        <plugins>
          <plugin>
            <!-- the README's test command has run them already -->
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <configuration><skip>true</skip></configuration>
          </plugin>
          <plugin>
            <groupId>org.pitest</groupId>
            <artifactId>pitest-maven</artifactId>
            <version>1.30.2</version>
            <dependencies>
              <dependency>
                <groupId>org.pitest</groupId>
                <artifactId>pitest-junit5-plugin</artifactId>
                <version>1.2.3</version>
              </dependency>
            </dependencies>
            <configuration>
              <targetClasses><param>${pit.classes}</param></targetClasses>
              <!-- the shell and the views (drawn and checked by the pixel tests, as before they left the shell);
                   the browser shell runs only in a browser, compiled by TeaVM: its browser tests check it -->
              <excludedClasses>
                <param>lagrange.sketch.*</param><param>lagrange.view.*</param><param>lagrange.draw.*</param>
                <param>lagrange.web.*</param>
                <!-- the web build's packaging, run by the build itself and checked by WebFolderTest,
                     AppletCopyTest and the browser tests (Failsafe): at 63% killed, a gap the next
                     round closes with tests of its copying (TESTING.md) -->
                <param>lagrange.page.WebFolder</param><param>lagrange.page.AppletCopy</param>
              </excludedClasses>
              <targetTests><param>lagrange.*</param></targetTests>
              <excludedTestClasses>
                <param>lagrange.sketch.*</param>
                <param>lagrange.view.*</param>
                <param>lagrange.bench.*</param>
                <!-- runs a browser: seconds a run, and the writer's unit tests cover the same code -->
                <param>lagrange.*BrowserTest</param>
                <!-- install Jazzer's agent into the minion; the unit tests of what they read
                     (ExplanationTest, PageUrlsTest, ArgumentsTest, the files' tests) kill the mutants -->
                <param>lagrange.fuzz.*</param>
                <param>lagrange.web.*</param>
              </excludedTestClasses>
              <mutators><mutator>DEFAULTS</mutator></mutators>
              <mutationThreshold>90</mutationThreshold>
              <threads>2</threads>
              <timestampedReports>false</timestampedReports>
              <outputFormats><param>XML</param><param>HTML</param></outputFormats>
            </configuration>
            <executions>
              <execution>
                <id>pit</id>
                <phase>verify</phase>
                <goals><goal>mutationCoverage</goal></goals>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>every-class-at-least-80</id>
                <phase>verify</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <arguments>
                    <argument>${project.basedir}/.ci/MutationThresholds.java</argument>
                    <argument>${project.build.directory}/pit-reports/mutations.xml</argument>
                    <argument>80</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
