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
    </resources>
    <testResources>
      <testResource>
        <directory>test</directory>
        <includes><include>*.properties</include></includes>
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
        </configuration>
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
              <excludedClasses><param>lagrange.sketch.*</param></excludedClasses>
              <targetTests><param>lagrange.*</param></targetTests>
              <excludedTestClasses>
                <param>lagrange.sketch.*</param>
                <param>lagrange.bench.*</param>
                <!-- runs a browser: seconds a run, and the writer's unit tests cover the same code -->
                <param>lagrange.page.*BrowserTest</param>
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
