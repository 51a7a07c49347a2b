<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>FootDefinitions</name>
    <message>
        <source>Foot length</source>
        <translation>足长</translation>
    </message>
    <message>
        <source>From the pternion (rearmost heel point, P4) to the tip of the longest toe, parallel to the foot axis (P4 to the tip of the second toe, P3); standing, weight on both feet.</source>
        <translation>从足跟后点（足跟最后点，P4）到最长脚趾尖的距离，平行于足轴（P4 到第二趾尖 P3）；站立，双脚均匀承重。</translation>
    </message>
    <message>
        <source>Foot width</source>
        <translation>足宽</translation>
    </message>
    <message>
        <source>Distance across the foot axis between the metatarsale tibiale (P1, 1st metatarsal head) and the metatarsale fibulare (P2, 5th metatarsal head).</source>
        <translation>垂直于足轴方向上，第一跖骨头内侧点（P1）与第五跖骨头外侧点（P2）之间的距离。</translation>
    </message>
    <message>
        <source>Ball girth</source>
        <translation>跖围</translation>
    </message>
    <message>
        <source>Tape round the foot over the metatarsale tibiale (P1) and fibulare (P2), in the plane through P1, P2 and the dorsal point P5; the tape bridges the arch (convex hull of the section).</source>
        <translation>软尺绕足一周，经过第一跖骨头内侧点（P1）和第五跖骨头外侧点（P2），位于 P1、P2 与足背点 P5 所在的平面内；软尺跨过足弓（截面的凸包）。</translation>
    </message>
    <message>
        <source>Instep girth</source>
        <translation>足背围</translation>
    </message>
    <message>
        <source>Shortest tape through the instep point (P6, dorsal prominence of the middle cuneiform) and round the sole, across the foot axis (convex hull of the section).</source>
        <translation>经过足背点（P6，中间楔骨的背侧突起）并绕过足底、横跨足轴的最短软尺长度（截面的凸包）。</translation>
    </message>
    <message>
        <source>Short heel girth</source>
        <translation>短跟围</translation>
    </message>
    <message>
        <source>Tape round the back of the heel (P4) and over the ankle-instep junction (P8), in the plane through P4 and P8 across the foot axis.</source>
        <translation>软尺绕过足跟后部（P4）并经过踝与足背的交界处（P8），位于经过 P4 和 P8、横跨足轴的平面内。</translation>
    </message>
    <message>
        <source>Height of metatarsus</source>
        <translation>跖骨高度</translation>
    </message>
    <message>
        <source>Height above the platform of the dorsal point over the metatarsal heads (P5).</source>
        <translation>跖骨头上方足背点（P5）距平台的高度。</translation>
    </message>
    <message>
        <source>Height of tarsus</source>
        <translation>跗骨高度</translation>
    </message>
    <message>
        <source>Height above the platform of the instep point (P6).</source>
        <translation>足背点（P6）距平台的高度。</translation>
    </message>
    <message>
        <source>Height of talus</source>
        <translation>距骨高度</translation>
    </message>
    <message>
        <source>Height above the platform of the highest point of the talus region (P7).</source>
        <translation>距骨区域最高点（P7）距平台的高度。</translation>
    </message>
    <message>
        <source>Metatarsale tibiale</source>
        <translation>第一跖骨头内侧点</translation>
    </message>
    <message>
        <source>Most medial prominence of the 1st metatarsal head.</source>
        <translation>第一跖骨头最内侧的突起。</translation>
    </message>
    <message>
        <source>Metatarsale fibulare</source>
        <translation>第五跖骨头外侧点</translation>
    </message>
    <message>
        <source>Most lateral prominence of the 5th metatarsal head.</source>
        <translation>第五跖骨头最外侧的突起。</translation>
    </message>
    <message>
        <source>Tip of the second toe</source>
        <translation>第二趾尖</translation>
    </message>
    <message>
        <source>Front end of the foot axis.</source>
        <translation>足轴的前端。</translation>
    </message>
    <message>
        <source>Pternion</source>
        <translation>足跟后点</translation>
    </message>
    <message>
        <source>Rearmost point of the heel; rear end of the foot axis.</source>
        <translation>足跟最后方的点；足轴的后端。</translation>
    </message>
    <message>
        <source>Metatarsus point</source>
        <translation>跖骨点</translation>
    </message>
    <message>
        <source>Dorsal point over the metatarsal heads (height H1).</source>
        <translation>跖骨头上方的足背点（高度 H1）。</translation>
    </message>
    <message>
        <source>Instep point</source>
        <translation>足背点</translation>
    </message>
    <message>
        <source>Dorsal prominence of the middle cuneiform (height H2, instep girth).</source>
        <translation>中间楔骨的背侧突起（高度 H2，足背围）。</translation>
    </message>
    <message>
        <source>Talus point</source>
        <translation>距骨点</translation>
    </message>
    <message>
        <source>Highest point of the talus region (height H3).</source>
        <translation>距骨区域的最高点（高度 H3）。</translation>
    </message>
    <message>
        <source>Ankle-instep junction</source>
        <translation>踝-足背交界点</translation>
    </message>
    <message>
        <source>Where the instep meets the front of the leg (short heel girth).</source>
        <translation>足背与小腿前侧相接处（短跟围）。</translation>
    </message>
    <message>
        <source>Tip of the longest toe</source>
        <translation>最长脚趾尖</translation>
    </message>
    <message>
        <source>Front end of the foot length.</source>
        <translation>足长的前端。</translation>
    </message>
</context>
<context>
    <name>Measurement</name>
    <message numerus="yes">
        <source> (%n warning(s))</source>
        <translation>
            <numerusform>（%n 条警告）</numerusform>
        </translation>
    </message>
    <message>
        <source>Unknown landmark &apos;%1&apos;; known landmarks: %2.</source>
        <translation>未知的标志点“%1”；已知标志点：%2。</translation>
    </message>
    <message>
        <source>Unknown measurement &apos;%1&apos;; known measurements: %2.</source>
        <translation>未知的测量项“%1”；已知测量项：%2。</translation>
    </message>
    <message>
        <source>Landmarks: P3 (second toe tip) and P4 (pternion) are on one vertical line, so they define no foot axis. Move one of them along the foot.</source>
        <translation>标志点：P3（第二趾尖）与 P4（足跟后点）位于同一竖直线上，无法确定足轴。请沿足的方向移动其中一个。</translation>
    </message>
    <message>
        <source>Landmark %1: the new position is not a finite point. Place it on the mesh.</source>
        <translation>标志点 %1：新位置不是有限坐标点。请将其放在网格上。</translation>
    </message>
    <message>
        <source>landmarks.json: &apos;%1&apos; is not an array [x, y, z] of numbers (mm). Fix or remove the file to start from the detected landmarks.</source>
        <translation>landmarks.json：“%1”不是由数字组成的数组 [x, y, z]（毫米）。请修正或删除该文件，以从检测到的标志点重新开始。</translation>
    </message>
    <message>
        <source>measurements.json: override &apos;%1&apos; is not a positive number of mm. Fix or remove it.</source>
        <translation>measurements.json：手动值“%1”不是正的毫米数。请修正或删除它。</translation>
    </message>
</context>
<context>
    <name>RigCalibration</name>
    <message>
        <source>Last calibration (%1) %2: %3</source>
        <translation>最近一次标定（%1）%2：%3</translation>
    </message>
    <message>
        <source>tower block</source>
        <translation>塔形标定块</translation>
    </message>
    <message>
        <source>line grid</source>
        <translation>线网格</translation>
    </message>
    <message>
        <source>The saved calibration has no date; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>保存的标定没有日期；请重新标定设备（Ctrl+Shift+K）。</translation>
    </message>
    <message>
        <source>The calibration is %1 days old (more than %2); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>该标定已有 %1 天（超过 %2 天）；请重新标定设备（Ctrl+Shift+K）。</translation>
    </message>
    <message>
        <source>%1 is not in the saved calibration; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 不在保存的标定中；请重新标定设备（Ctrl+Shift+K）。</translation>
    </message>
    <message>
        <source>%1 was replaced (serial %2, calibrated %3); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 已被更换（序列号 %2，标定时为 %3）；请重新标定设备（Ctrl+Shift+K）。</translation>
    </message>
</context>
<context>
    <name>Stages</name>
    <message>
        <source>Load mesh</source>
        <translation>加载网格</translation>
    </message>
    <message>
        <source>no mesh file chosen: open a mesh (STL, PLY or OBJ)</source>
        <translation>未选择网格文件：请打开网格（STL、PLY 或 OBJ）</translation>
    </message>
    <message>
        <source>reading %1</source>
        <translation>正在读取 %1</translation>
    </message>
    <message>
        <source>%1 triangles, area %2 cm², %3, %4 boundary edges</source>
        <translation>%1 个三角形，面积 %2 cm²，%3，%4 条边界边</translation>
    </message>
    <message>
        <source>watertight, volume %1 cm³</source>
        <translation>封闭，体积 %1 cm³</translation>
    </message>
    <message>
        <source>not watertight</source>
        <translation>未封闭</translation>
    </message>
    <message>
        <source>Check mesh</source>
        <translation>检查网格</translation>
    </message>
    <message>
        <source>%1 cameras averaged, %2 valid depth pixels</source>
        <translation>已对 %1 台相机取平均，%2 个有效深度像素</translation>
    </message>
    <message>
        <source>Average depth frames</source>
        <translation>对深度帧取平均</translation>
    </message>
    <message>
        <source>no capture: open a session or capture one</source>
        <translation>无采集数据：请打开会话或进行一次采集</translation>
    </message>
    <message>
        <source>min_valid_mm must be below max_valid_mm</source>
        <translation>min_valid_mm 必须小于 max_valid_mm</translation>
    </message>
    <message>
        <source>Measure foot</source>
        <translation>测量足部</translation>
    </message>
    <message>
        <source>ball_from_fraction (%1) must be smaller than ball_to_fraction (%2)</source>
        <translation>ball_from_fraction (%1) 必须小于 ball_to_fraction (%2)</translation>
    </message>
    <message>
        <source>min_foot_length_mm (%1) must be smaller than max_foot_length_mm (%2)</source>
        <translation>min_foot_length_mm (%1) 必须小于 max_foot_length_mm (%2)</translation>
    </message>
    <message>
        <source>talus_fraction (%1) must be smaller than instep_fraction (%2): the talus point lies behind the instep point</source>
        <translation>talus_fraction (%1) 必须小于 instep_fraction (%2)：距骨点位于足背点之后</translation>
    </message>
    <message>
        <source>finding landmarks</source>
        <translation>正在查找解剖标志点</translation>
    </message>
    <message>
        <source>%1 foot: chosen in the options</source>
        <translation>足（%1）：由选项指定</translation>
    </message>
    <message>
        <source>measuring girths</source>
        <translation>正在测量围长</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points</source>
        <translation>%1 个点云，%2 个点</translation>
    </message>
    <message>
        <source>Depth to clouds (band-pass)</source>
        <translation>深度转点云（带通）</translation>
    </message>
    <message>
        <source>z_min_mm must be below z_max_mm</source>
        <translation>z_min_mm 必须小于 z_max_mm</translation>
    </message>
    <message>
        <source>tower calibration of %1 cameras, mean residual %2 mm (%3)</source>
        <translation>塔块标定：%1 台相机，平均残差 %2 mm（%3）</translation>
    </message>
    <message>
        <source>Tower-block calibration</source>
        <translation>塔块标定</translation>
    </message>
    <message>
        <source>min_radius_px must be below max_radius_px</source>
        <translation>min_radius_px 必须小于 max_radius_px</translation>
    </message>
    <message>
        <source>Apply the calibration</source>
        <translation>应用标定</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左足</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右足</translation>
    </message>
    <message>
        <source>%1: %2 of %3 depth pixels removed (IR threshold %4)</source>
        <translation>%1：已移除 %3 个深度像素中的 %2 个（IR 阈值 %4）</translation>
    </message>
    <message>
        <source>Reflection filter: camera %1 has no IR image of %2 x %3 pixels to go with its depth; capture the IR frames or turn the filter off.</source>
        <translation>反射滤波：相机 %1 没有与其深度图对应的 %2 x %3 像素 IR 图像；请采集 IR 帧或关闭该滤波器。</translation>
    </message>
    <message>
        <source>Reflection filter (IR Otsu mask)</source>
        <translation>反射滤波（IR Otsu 掩膜）</translation>
    </message>
    <message>
        <source>opening_kernel_px must be odd</source>
        <translation>opening_kernel_px 必须为奇数</translation>
    </message>
    <message>
        <source>Stand the foot on the platform</source>
        <translation>将足部置于平台上</translation>
    </message>
    <message>
        <source>Fill the top and the sole</source>
        <translation>填补顶面和足底</translation>
    </message>
    <message>
        <source>%1 points on top, %2 under the sole</source>
        <translation>顶面 %1 个点，足底 %2 个点</translation>
    </message>
    <message>
        <source>Poisson mesh</source>
        <translation>泊松网格</translation>
    </message>
    <message>
        <source>Hoppe surface</source>
        <translation>Hoppe 曲面</translation>
    </message>
    <message>
        <source>HSI segmentation</source>
        <translation>HSI 分割</translation>
    </message>
    <message>
        <source>Line-grid calibration</source>
        <translation>线栅标定</translation>
    </message>
    <message>
        <source>Reconstruction by projection</source>
        <translation>投影重建</translation>
    </message>
    <message>
        <source>Surface voxels of one foot</source>
        <translation>单脚表面体素</translation>
    </message>
    <message>
        <source>Load point clouds</source>
        <translation>加载点云</translation>
    </message>
    <message>
        <source>choose the cloud files (PLY or PCD), one per view</source>
        <translation>请选择点云文件（PLY 或 PCD），每个视角一个</translation>
    </message>
    <message>
        <source>There is no %1 foot in this capture (the registration&apos;s &apos;feet&apos; option leaves it out).</source>
        <translation>此次采集中没有%1脚（配准的“feet”选项将其排除）。</translation>
    </message>
    <message>
        <source>Calibrate the camera (chessboard)</source>
        <translation>标定相机（棋盘格）</translation>
    </message>
    <message>
        <source>Dense matching along the epipolar lines</source>
        <translation>沿极线的稠密匹配</translation>
    </message>
    <message>
        <source>Scale from the marker</source>
        <translation>由标记确定尺度</translation>
    </message>
    <message>
        <source>Reconstruct from two photos</source>
        <translation>由两张照片重建</translation>
    </message>
    <message>
        <source>Measure the wound</source>
        <translation>测量伤口</translation>
    </message>
    <message>
        <source>Mesh the wound region</source>
        <translation>对伤口区域进行网格化</translation>
    </message>
    <message>
        <source>Load wound photo</source>
        <translation>加载伤口照片</translation>
    </message>
    <message>
        <source>Wound segmentation</source>
        <translation>伤口分割</translation>
    </message>
    <message>
        <source>loading the wound knowledge</source>
        <translation>正在加载伤口知识</translation>
    </message>
    <message>
        <source>segmenting (%1)</source>
        <translation>正在分割（%1）</translation>
    </message>
    <message>
        <source>no wound found; check the photo or draw the outline</source>
        <translation>未找到伤口；请检查照片或手动绘制轮廓</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score</source>
        <translation>组织类别与 WBP 评分</translation>
    </message>
    <message>
        <source>classifying wound tissue</source>
        <translation>正在分类伤口组织</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score of the wound</source>
        <translation>伤口的组织类别与 WBP 评分</translation>
    </message>
    <message>
        <source>classifying the wound bed&apos;s tissue</source>
        <translation>正在分类伤口床组织</translation>
    </message>
    <message>
        <source>loading the wound network</source>
        <translation>正在加载伤口分割网络</translation>
    </message>
    <message>
        <source>%1; the feet are meshed from the visual hull only</source>
        <translation>%1；双脚仅由视觉外壳生成网格</translation>
    </message>
    <message>
        <source>fusion with the RGB-D clouds is off (rgbd.fuse)</source>
        <translation>与 RGB-D 点云的融合已关闭（rgbd.fuse）</translation>
    </message>
    <message>
        <source>no session folder, so no RGB-D clouds</source>
        <translation>没有会话文件夹，因此没有 RGB-D 点云</translation>
    </message>
    <message>
        <source>the session has no RGB-D clouds (session.json &quot;rgbd&quot;.&quot;clouds&quot;)</source>
        <translation>会话中没有 RGB-D 点云（session.json &quot;rgbd&quot;.&quot;clouds&quot;）</translation>
    </message>
    <message>
        <source>RGB-D cloud of %1 not usable: %2</source>
        <translation>%1 的 RGB-D 点云不可用：%2</translation>
    </message>
    <message>
        <source>the RGB-D clouds could not be registered (%1); check that they are in the platform&apos;s world frame, in mm</source>
        <translation>无法配准 RGB-D 点云（%1）；请检查它们是否位于平台的世界坐标系中，单位为 mm</translation>
    </message>
    <message>
        <source>%1 RGB-D views, %2 points; registered feet: left %3, right %4 points</source>
        <translation>%1 个 RGB-D 视图，%2 个点；已配准的脚：左 %3 个点，右 %4 个点</translation>
    </message>
    <message>
        <source>RGB-D clouds of the session</source>
        <translation>会话的 RGB-D 点云</translation>
    </message>
    <message>
        <source>%1 foot: %2; meshed from the visual hull only</source>
        <translation>%1 脚：%2；仅由视觉外壳生成网格</translation>
    </message>
    <message>
        <source>only %1 RGB-D points</source>
        <translation>仅有 %1 个 RGB-D 点</translation>
    </message>
    <message>
        <source>the RGB-D points have no normals</source>
        <translation>RGB-D 点没有法向量</translation>
    </message>
    <message>
        <source>overlap %1 %, residual %2 mm, correction %3 mm / %4 deg</source>
        <translation>重叠 %1 %，残差 %2 mm，校正 %3 mm / %4°</translation>
    </message>
    <message>
        <source>the RGB-D points do not fit the hull (%1; limits: overlap %2 %, residual %3 mm, %4 mm, %5 deg): the clouds are probably in another frame or of another foot; check the RGB-D calibration</source>
        <translation>RGB-D 点与外壳不吻合（%1；限值：重叠 %2 %，残差 %3 mm，%4 mm，%5°）：点云可能位于其他坐标系或属于另一只脚；请检查 RGB-D 标定</translation>
    </message>
    <message>
        <source>%1 foot fused: %2 depth points + %3 of %4 hull points, %5 hull points in seen free space dropped (%6)</source>
        <translation>%1 脚已融合：%2 个深度点 + %4 个外壳点中的 %3 个，舍弃了 %5 个位于已观测空闲空间中的外壳点（%6）</translation>
    </message>
    <message>
        <source>Fuse RGB-D and hull</source>
        <translation>融合 RGB-D 与外壳</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed coarse_correspondence_mm</source>
        <translation>fine_correspondence_mm 不得大于 coarse_correspondence_mm</translation>
    </message>
    <message>
        <source>%1 foot: hull only (%2)</source>
        <translation>%1 脚：仅外壳（%2）</translation>
    </message>
    <message>
        <source>Foot surface</source>
        <translation>足部表面</translation>
    </message>
    <message>
        <source>final surface reprojected into %1 views: IoU min %2</source>
        <translation>最终表面重投影到 %1 个视图：最小 IoU %2</translation>
    </message>
    <message>
        <source>Surface reprojection IoU</source>
        <translation>表面重投影 IoU</translation>
    </message>
    <message>
        <source>; saved by the calibration wizard on %1</source>
        <translation>；由标定向导于 %1 保存</translation>
    </message>
    <message>
        <source>; computed from the session&apos;s tower frames</source>
        <translation>；由本次会话的塔形标定块图像计算</translation>
    </message>
    <message>
        <source>Rig calibration (tower block)</source>
        <translation>设备标定（塔形标定块）</translation>
    </message>
    <message>
        <source>choose the session folder (option &apos;session&apos;)</source>
        <translation>请选择会话文件夹（选项“session”）</translation>
    </message>
    <message>
        <source>Bundle adjustment of all photos</source>
        <translation>所有照片的光束法平差</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (inferred from their extent)</source>
        <translation>%1 个点云，%2 个点；文件单位为 %3（由其范围推断）</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (given)</source>
        <translation>%1 个点云，%2 个点；文件单位为 %3（已指定）</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>%1: value %2%4, limit %3%4</source>
        <translation>%1：值 %2%4，限值 %3%4</translation>
    </message>
    <message>
        <source>The left and right foot lengths differ by %1 mm (more than %2 mm): check the capture or the landmarks of both feet</source>
        <translation>左右脚长相差 %1 mm（超过 %2 mm）：请检查采集或双脚的标志点</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, below the adult range (at least %4): check the mesh and the landmarks</source>
        <translation>%1脚：%2 / 脚长为 %3，低于成人范围（至少 %4）：请检查网格和标志点</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, above the adult range (at most %4): check the mesh and the landmarks</source>
        <translation>%1脚：%2 / 脚长为 %3，高于成人范围（至多 %4）：请检查网格和标志点</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of %3 views registered (at least %4 must cover the foot): parts of the surface are guessed; capture again</source>
        <translation>%1脚：%3 个视图中仅 %2 个完成配准（至少需 %4 个覆盖脚部）：部分表面为推测；请重新采集</translation>
    </message>
    <message>
        <source>%1 foot: view %2 fits the others with a residual of %3 mm (more than %4 mm): the foot may have moved or the calibration is off</source>
        <translation>%1脚：视图 %2 与其他视图的残差为 %3 mm（超过 %4 mm）：脚可能移动过或标定有误</translation>
    </message>
    <message>
        <source>%1 foot: the sole is missing (floor contact covers %2 % of length x width, at least %3 % expected): the girths round the sole are not reliable</source>
        <translation>%1脚：缺少足底（地面接触仅覆盖长×宽的 %2 %，预期至少 %3 %）：足底周围的围度不可靠</translation>
    </message>
    <message>
        <source>The registration kept none of the %1 points of the %2 foot: the platform cut and the isolated-point filter removed them all. The cloud may be too sparse (see register.outlier_radius_mm and register.outlier_min_neighbours), below the platform or in other units (--units); check the cloud files.</source>
        <translation>配准未保留%2脚的 %1 个点中的任何一个：平台裁切和孤立点滤波将其全部移除。点云可能过于稀疏（参见 register.outlier_radius_mm 和 register.outlier_min_neighbours）、位于平台下方或使用其他单位（--units）；请检查点云文件。</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of its %3 views registered: the foot may be seen from one side only and the other guessed; capture again</source>
        <translation>%1脚：%3 个视图中仅 %2 个完成配准：可能只从一侧看到脚，另一侧为推测；请重新采集</translation>
    </message>
</context>
<context>
    <name>Tissue</name>
    <message>
        <source>Granulation</source>
        <translation>肉芽组织</translation>
    </message>
    <message>
        <source>Slough (fibrin)</source>
        <translation>腐肉（纤维蛋白）</translation>
    </message>
    <message>
        <source>Necrosis</source>
        <translation>坏死</translation>
    </message>
    <message>
        <source>Other (white)</source>
        <translation>其他（白色）</translation>
    </message>
</context>
<context>
    <name>Workflows</name>
    <message>
        <source>Foot scan</source>
        <translation>足部扫描</translation>
    </message>
    <message>
        <source>Scan both feet, review the mesh, landmarks and girths, export them.</source>
        <translation>扫描双足，检查网格、解剖标志点和围长，然后导出。</translation>
    </message>
    <message>
        <source>Wound review</source>
        <translation>创面评估</translation>
    </message>
    <message>
        <source>Review a skin ulcer in 3D and follow its area, depth and volume.</source>
        <translation>以三维方式查看皮肤溃疡，并跟踪其面积、深度和体积的变化。</translation>
    </message>
</context>
<context>
    <name>geometry</name>
    <message>
        <source>Register the %1 foot: only %2 of its %3 views fit (at least %4 needed; refused: %5). Check the clouds&apos; poses and units, raise max_pose_error_mm or max_pose_error_deg with register.global on, or lower register.min_views.</source>
        <translation>配准%1脚：其 %3 个视图中仅 %2 个吻合（至少需要 %4 个；被拒绝：%5）。请检查点云的位姿和单位，在开启 register.global 时提高 max_pose_error_mm 或 max_pose_error_deg，或降低 register.min_views。</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Smoothing the left foot (MLS)</source>
        <translation>平滑左脚（MLS）</translation>
    </message>
    <message>
        <source>Smoothing the right foot (MLS)</source>
        <translation>平滑右脚（MLS）</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::OpenNI2Source</name>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>OpenNI2 深度相机（已连接 %1 台）</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SequentialCapture</name>
    <message>
        <source>%1 sent no frame for %2 s; check its cable and power, then capture again</source>
        <translation>%1 已 %2 秒未发送图像；请检查其线缆和电源，然后重新采集</translation>
    </message>
    <message>
        <source>%1 disconnected during the capture; reconnect it and capture again</source>
        <translation>%1 在采集过程中断开；请重新连接后再次采集</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SessionPlaybackSource</name>
    <message>
        <source>Recorded session %1 (%2 frames per camera, looped)</source>
        <translation>已录制的会话 %1（每台相机 %2 帧，循环播放）</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::ThreadedSource</name>
    <message>
        <source>%1: the device stopped responding (cable or power?); reconnect it and restart the previews</source>
        <translation>%1：设备停止响应（线缆或电源？）；请重新连接并重新启动预览</translation>
    </message>
</context>
<context>
    <name>pedis::app::AcquisitionController</name>
    <message>
        <source>&amp;Rig</source>
        <translation>装置(&amp;R)</translation>
    </message>
    <message>
        <source>Simulated RGB-D rig (4 cameras)</source>
        <translation>模拟 RGB-D 装置（4 台相机）</translation>
    </message>
    <message>
        <source>Simulated colour rig (5 cameras)</source>
        <translation>模拟彩色装置（5 台相机）</translation>
    </message>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>OpenNI2 深度相机（已连接 %1 台）</translation>
    </message>
    <message>
        <source>Webcams (%1 connected)</source>
        <translation>网络摄像头（已连接 %1 台）</translation>
    </message>
    <message>
        <source>Real devices: none built in</source>
        <translation>真实设备：未内置任何设备</translation>
    </message>
    <message>
        <source>Live &amp;previews</source>
        <translation>实时预览(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Calibrate the rig...</source>
        <translation>标定装置(&amp;C)...</translation>
    </message>
    <message>
        <source>Capture the &amp;feet...</source>
        <translation>采集双脚(&amp;F)...</translation>
    </message>
    <message>
        <source>No webcam is connected; plug one in and try again.</source>
        <translation>未连接网络摄像头；请插入一台后重试。</translation>
    </message>
    <message>
        <source>Live previews</source>
        <translation>实时预览</translation>
    </message>
    <message>
        <source>Folder of the new visit (%1)</source>
        <translation>新就诊的文件夹（%1）</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <source>Saved in %1</source>
        <translation>保存在 %1</translation>
    </message>
    <message>
        <source>A webcam is calibrated on its own with Calibrate &gt; Wound camera (chessboard); the webcams have no rig calibration.</source>
        <translation>网络摄像头通过“标定 &gt; 伤口相机（棋盘格）”单独标定；网络摄像头没有设备组标定。</translation>
    </message>
    <message>
        <source>%1

Capture with this calibration anyway?</source>
        <translation>%1

仍然使用此标定进行采集吗？</translation>
    </message>
    <message>
        <source>No calibration saved for this rig: calibrate it (Ctrl+Shift+K) before capturing</source>
        <translation>该设备没有已保存的标定：采集前请先标定（Ctrl+Shift+K）</translation>
    </message>
    <message>
        <source>Saved in %1, copied from %2</source>
        <translation>保存在 %1，复制自 %2</translation>
    </message>
    <message>
        <source>This rig has no saved calibration. Calibrate it first (Workflow &gt; Calibrate the rig, Ctrl+Shift+K), then capture.</source>
        <translation>该设备没有已保存的标定。请先标定（工作流程 &gt; 标定设备，Ctrl+Shift+K），然后再采集。</translation>
    </message>
    <message>
        <source>Calibrated from %1</source>
        <translation>标定来源：%1</translation>
    </message>
    <message>
        <source>Wound camera calibration unreadable: %1</source>
        <translation>伤口相机标定无法读取：%1</translation>
    </message>
    <message>
        <source>Wound camera: calibrated from this session&apos;s chessboard photos when the pipeline runs</source>
        <translation>伤口相机：运行流程时根据本次会话的棋盘格照片标定</translation>
    </message>
    <message>
        <source>No wound camera calibration: calibrate it (Calibrate &gt; Wound camera) before importing photos</source>
        <translation>没有伤口相机标定：导入照片前请先标定（标定 &gt; 伤口相机）</translation>
    </message>
    <message>
        <source>from this session&apos;s chessboard photos</source>
        <translation>根据本次会话的棋盘格照片</translation>
    </message>
    <message>
        <source>Wound camera %1: chessboard calibration %2, RMS %3 px (%4 photos)</source>
        <translation>伤口相机 %1：棋盘格标定 %2，RMS %3 px（%4 张照片）</translation>
    </message>
    <message>
        <source>Tower block calibration from this session&apos;s frames: mean residual %1 mm, %2 cameras</source>
        <translation>根据本次会话帧的塔形标定块标定：平均残差 %1 mm，%2 台相机</translation>
    </message>
    <message>
        <source>Line-grid calibration from this session&apos;s images: RMS %1 px, %2 cameras</source>
        <translation>根据本次会话图像的线网格标定：RMS %1 px，%2 台相机</translation>
    </message>
    <message>
        <source>%1
No calibration saved by the wizard; calibrate the rig (Ctrl+Shift+K) to reuse one</source>
        <translation>%1
向导未保存标定；请标定设备（Ctrl+Shift+K）以便重复使用</translation>
    </message>
    <message>
        <source>New &amp;visit...</source>
        <translation>新建就诊(&amp;V)...</translation>
    </message>
    <message>
        <source>Capture the open visit %1 again? Its frames are kept aside in the visit&apos;s folder; the patient and visit stay the same.</source>
        <translation>重新采集已打开的就诊 %1？其帧将另存于该就诊的文件夹中；患者和就诊保持不变。</translation>
    </message>
    <message>
        <source>Capture again</source>
        <translation>重新采集</translation>
    </message>
    <message>
        <source>New visit...</source>
        <translation>新建就诊...</translation>
    </message>
    <message>
        <source>New visit</source>
        <translation>新建就诊</translation>
    </message>
    <message>
        <source>Rig of this visit:</source>
        <translation>本次就诊的采集装置：</translation>
    </message>
    <message>
        <source>Folder of the new visit (an empty one)</source>
        <translation>新就诊的文件夹（空文件夹）</translation>
    </message>
    <message>
        <source>Unknown rig &apos;%1&apos;; choose one of: %2.</source>
        <translation>未知的采集装置“%1”；请从以下选择：%2。</translation>
    </message>
    <message>
        <source>%1 already holds a visit; choose an empty folder for the new one (or open that visit and capture it again).</source>
        <translation>%1 已包含一次就诊；请为新就诊选择一个空文件夹（或打开该就诊并重新采集）。</translation>
    </message>
</context>
<context>
    <name>pedis::app::FootReviewController</name>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Move %1 (%2 foot)</source>
        <translation>移动 %1（%2脚）</translation>
    </message>
    <message>
        <source>Set %1 (%2 foot)</source>
        <translation>设置 %1（%2脚）</translation>
    </message>
    <message>
        <source>Reset %1 to automatic (%2 foot)</source>
        <translation>将 %1 恢复为自动值（%2脚）</translation>
    </message>
    <message>
        <source>%1 foot: the saved landmarks and values were not applied: %2</source>
        <translation>%1脚：未应用已保存的标志点和数值：%2</translation>
    </message>
    <message>
        <source>%1 on the %2 foot: measurements recomputed in %3 ms</source>
        <translation>%2脚的 %1：测量值已在 %3 毫秒内重新计算</translation>
    </message>
    <message>
        <source>%1 (%2 foot): %3
%4
Used by: %5
Drag to move it on the surface.</source>
        <translation>%1（%2脚）：%3
%4
用于：%5
拖动可在表面上移动它。</translation>
    </message>
    <message>
        <source>Re-measuring the %1 foot...</source>
        <translation>正在重新测量%1脚...</translation>
    </message>
    <message>
        <source>%1 foot re-measured.</source>
        <translation>%1脚已重新测量。</translation>
    </message>
    <message>
        <source>Both feet</source>
        <translation>双脚</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左脚</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右脚</translation>
    </message>
</context>
<context>
    <name>pedis::app::MainWindow</name>
    <message>
        <source>Pedis</source>
        <translation>Pedis</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Open a mesh or a session to begin.</source>
        <translation>打开网格或会话以开始。</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>处理步骤</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>新建会话(&amp;N)</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>新建会话</translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation>打开会话(&amp;O)...</translation>
    </message>
    <message>
        <source>Open &amp;mesh...</source>
        <translation>打开网格(&amp;M)...</translation>
    </message>
    <message>
        <source>Open mesh</source>
        <translation>打开网格</translation>
    </message>
    <message>
        <source>Meshes (*.stl *.ply *.obj)</source>
        <translation>网格文件 (*.stl *.ply *.obj)</translation>
    </message>
    <message>
        <source>Recent sessions</source>
        <translation>最近的会话</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>保存会话(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Report as PDF...</source>
        <translation>导出报告为 PDF(&amp;R)...</translation>
    </message>
    <message>
        <source>&amp;Print report...</source>
        <translation>打印报告(&amp;P)...</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>会话另存为(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Workflow</source>
        <translation>工作流程(&amp;W)</translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation>处理流程(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>重置相机(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>系统默认</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About Pedis</source>
        <translation>关于 Pedis(&amp;A)</translation>
    </message>
    <message>
        <source>Session options not applied: %1</source>
        <translation>未应用会话选项：%1</translation>
    </message>
    <message>
        <source>Pipeline finished.</source>
        <translation>处理流程已完成。</translation>
    </message>
    <message>
        <source>Pipeline stopped: see the stage list.</source>
        <translation>处理流程已停止：请查看步骤列表。</translation>
    </message>
    <message>
        <source>Running...</source>
        <translation>正在运行...</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>正在打开 %1</translation>
    </message>
    <message>
        <source>About Pedis</source>
        <translation>关于 Pedis</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>The language will change the next time Pedis starts.</source>
        <translation>语言将在下次启动 Pedis 时更改。</translation>
    </message>
    <message>
        <source>Change options of %1</source>
        <translation>更改 %1 的选项</translation>
    </message>
    <message>
        <source>Stage options</source>
        <translation>阶段选项</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>测量值</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <source>Foot &amp;meshes...</source>
        <translation>足部网格(&amp;M)...</translation>
    </message>
    <message>
        <source>Export foot meshes (the file name is the folder; one file per foot)</source>
        <translation>导出足部网格（文件名所在目录即输出目录；每只脚一个文件）</translation>
    </message>
    <message>
        <source>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</translation>
    </message>
    <message>
        <source>Measurements (CSV, JSON)...</source>
        <translation>测量值（CSV、JSON）...</translation>
    </message>
    <message>
        <source>Export measurements</source>
        <translation>导出测量值</translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation>CSV (*.csv);;JSON (*.json)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>no stage</source>
        <translation>无阶段</translation>
    </message>
    <message>
        <source>Options of %1 changed; re-running from there.</source>
        <translation>%1 的选项已更改；从该阶段重新运行。</translation>
    </message>
    <message>
        <source>Export meshes</source>
        <translation>导出网格</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a mesh format; choose stl, ply or obj.</source>
        <translation>“%1”不是网格格式；请选择 stl、ply 或 obj。</translation>
    </message>
    <message>
        <source>No foot has been measured yet: run the pipeline first.</source>
        <translation>尚未测量任何脚：请先运行处理流程。</translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation>替换文件？</translation>
    </message>
    <message>
        <source>These files exist:
%1

Replace them?</source>
        <translation>以下文件已存在：
%1

是否替换？</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>无法创建文件夹 %1；请检查路径和权限</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>Choose a file ending in .csv or .json.</source>
        <translation>请选择以 .csv 或 .json 结尾的文件。</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;Foot scanning and skin-ulcer review workstation.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK %3, PCL %4, OpenCV %5 and Eigen %6.&lt;/p&gt;&lt;p&gt;The default wound segmentation is learned from the Foot Ulcer Segmentation Challenge data (Wang et al., FUSeg, MICCAI 2021), licensed CC BY-NC 4.0: non-commercial use.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;足部扫描与皮肤溃疡评估工作站。&lt;/p&gt;&lt;p&gt;基于 Qt %2、VTK %3、PCL %4、OpenCV %5 和 Eigen %6 构建。&lt;/p&gt;&lt;p&gt;默认的伤口分割模型学习自足部溃疡分割挑战赛数据（Wang 等，FUSeg，MICCAI 2021），采用 CC BY-NC 4.0 许可：仅限非商业用途。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>首选项(&amp;P)...</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>记录：%1</translation>
    </message>
    <message>
        <source>Wound photo</source>
        <translation>伤口照片</translation>
    </message>
    <message>
        <source>Wound measurements</source>
        <translation>伤口测量</translation>
    </message>
    <message>
        <source>&amp;Import wound photos...</source>
        <translation>导入伤口照片(&amp;I)...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>导入伤口照片</translation>
    </message>
    <message>
        <source>Wound session created in %1</source>
        <translation>已在 %1 创建伤口会话</translation>
    </message>
    <message>
        <source>&amp;Calibrate</source>
        <translation>标定(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Wound camera (chessboard)...</source>
        <translation>伤口相机（棋盘格）(&amp;W)...</translation>
    </message>
    <message>
        <source>Wound camera calibrated: %1 (File &gt; Import wound photos uses it)</source>
        <translation>伤口相机已标定：%1（“文件 &gt; 导入伤口照片”将使用它）</translation>
    </message>
    <message>
        <source>Segmentation</source>
        <translation>分割</translation>
    </message>
    <message>
        <source>HSI silhouettes on the blue background (line-grid document §2.3): the foot as seen, background darkened, outline in yellow.</source>
        <translation>蓝色背景上的 HSI 轮廓（线栅文档 §2.3）：所见的足部，背景变暗，轮廓为黄色。</translation>
    </message>
    <message>
        <source>%1 % removed, %2 % outside the band-pass</source>
        <translation>已去除 %1 %，%2 % 在带通范围外</translation>
    </message>
    <message>
        <source>IR masks (RGB-D document §4.2: Otsu threshold of the IR image, opening; the mask selects the depth pixels). %1 removed by the mask (reflections), %2 kept but outside the band-pass; grey: the IR image.</source>
        <translation>IR 掩膜（RGB-D 文档 §4.2：IR 图像的 Otsu 阈值、开运算；掩膜选择深度像素）。%1 被掩膜去除（反射），%2 保留但在带通范围外；灰色：IR 图像。</translation>
    </message>
    <message>
        <source>3D &amp;items</source>
        <translation>三维项目(&amp;I)</translation>
    </message>
    <message>
        <source>3D items</source>
        <translation>三维项目</translation>
    </message>
    <message>
        <source>Camera clouds</source>
        <translation>相机点云</translation>
    </message>
    <message>
        <source>Each camera&apos;s cloud, one colour per camera</source>
        <translation>每台相机的点云，每台相机一种颜色</translation>
    </message>
    <message>
        <source>Fused clouds</source>
        <translation>融合点云</translation>
    </message>
    <message>
        <source>Each foot&apos;s registered (fused) cloud</source>
        <translation>每只脚配准（融合）后的点云</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>网格</translation>
    </message>
    <message>
        <source>Each foot&apos;s mesh with its girths and landmarks</source>
        <translation>每只脚的网格及其围长和标志点</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左脚</translation>
    </message>
    <message>
        <source>Everything of the left foot</source>
        <translation>左脚的全部内容</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右脚</translation>
    </message>
    <message>
        <source>Everything of the right foot</source>
        <translation>右脚的全部内容</translation>
    </message>
    <message>
        <source>Stop the running stages (Esc); finished results are kept</source>
        <translation>停止正在运行的阶段（Esc）；已完成的结果会保留</translation>
    </message>
    <message>
        <source>%1 - Pedis</source>
        <translation>%1 - Pedis</translation>
    </message>
    <message>
        <source>Save the changes before opening another session?</source>
        <translation>打开另一个会话前保存更改吗？</translation>
    </message>
    <message>
        <source>The session was saved before attaching it: the records keep the values on screen.</source>
        <translation>会话在关联前已保存：记录保留屏幕上的数值。</translation>
    </message>
    <message>
        <source>Save the changes before starting a new session?</source>
        <translation>开始新会话前保存更改吗？</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>打开会话文件夹</translation>
    </message>
    <message>
        <source>Save the changes before opening a mesh?</source>
        <translation>打开网格前保存更改吗？</translation>
    </message>
    <message>
        <source>Save the changes before switching to another workflow?</source>
        <translation>切换到其他工作流程前保存更改吗？</translation>
    </message>
    <message>
        <source>Save the changes before opening the new capture?</source>
        <translation>打开新的采集前保存更改吗？</translation>
    </message>
    <message>
        <source>(the values on screen, with their unsaved changes)</source>
        <translation>（屏幕上的数值，含未保存的更改）</translation>
    </message>
    <message>
        <source>Save the changes before opening the new wound session?</source>
        <translation>打开新的伤口会话前保存更改吗？</translation>
    </message>
    <message>
        <source>A pipeline is running. Save the changes before quitting? The run is stopped.</source>
        <translation>流程正在运行。退出前保存更改吗？运行将被停止。</translation>
    </message>
    <message>
        <source>Save the changes before quitting?</source>
        <translation>退出前保存更改吗？</translation>
    </message>
</context>
<context>
    <name>pedis::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>Records database</source>
        <translation>记录数据库</translation>
    </message>
    <message>
        <source>SQLite file on this workstation</source>
        <translation>本工作站上的 SQLite 文件</translation>
    </message>
    <message>
        <source>PostgreSQL database shared by the clinic</source>
        <translation>诊所共享的 PostgreSQL 数据库</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Not saved: used until Pedis quits. To connect at start-up, put it in ~/.pgpass (mode 0600) or in the environment variable PEDIS_PG_PASSWORD.</source>
        <translation>不保存：仅在 Pedis 退出前使用。若要启动时连接，请写入 ~/.pgpass（权限 0600）或环境变量 PEDIS_PG_PASSWORD。</translation>
    </message>
    <message>
        <source>Test connection</source>
        <translation>测试连接</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>主机</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>数据库</translation>
    </message>
    <message>
        <source>User</source>
        <translation>用户</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>密码</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>系统默认</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Language (at the next start)</source>
        <translation>语言（下次启动时生效）</translation>
    </message>
    <message>
        <source>Autosave the open session after</source>
        <translation>自动保存已打开会话的间隔</translation>
    </message>
    <message>
        <source>Records database file</source>
        <translation>记录数据库文件</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite *.db)</source>
        <translation>SQLite (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Give the PostgreSQL server&apos;s host name or address.</source>
        <translation>请填写 PostgreSQL 服务器的主机名或地址。</translation>
    </message>
    <message>
        <source>Give the name of the clinic&apos;s database.</source>
        <translation>请填写诊所数据库的名称。</translation>
    </message>
    <message>
        <source>Connecting...</source>
        <translation>正在连接...</translation>
    </message>
    <message>
        <source>Connected to %1 (records schema version %2).</source>
        <translation>已连接到 %1（记录架构版本 %2）。</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>无法连接：%1</translation>
    </message>
    <message>
        <source>After each edit of the open session, its autosave is written this long after it (1 s, the default: half a second after it), so that a crash loses no edit. Off: only Save keeps the edits.</source>
        <translation>每次编辑打开的会话后，在此时长后写入自动保存（默认 1 s：编辑后半秒），以免崩溃丢失任何编辑。关闭：仅“保存”会保留编辑。</translation>
    </message>
</context>
<context>
    <name>pedis::app::RecordsPage</name>
    <message>
        <source>Search patients</source>
        <translation>搜索患者</translation>
    </message>
    <message>
        <source>Add patient...</source>
        <translation>添加患者...</translation>
    </message>
    <message>
        <source>Visit, scan or note</source>
        <translation>就诊、扫描或备注</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>详情</translation>
    </message>
    <message>
        <source>Add visit...</source>
        <translation>添加就诊...</translation>
    </message>
    <message>
        <source>Add note...</source>
        <translation>添加备注...</translation>
    </message>
    <message>
        <source>Attach open session</source>
        <translation>关联已打开的会话</translation>
    </message>
    <message>
        <source>Records the session open in the main window, with its measurements, as a scan of the selected visit.</source>
        <translation>将主窗口中打开的会话及其测量值记录为所选就诊的一次扫描。</translation>
    </message>
    <message>
        <source>Open scan&apos;s session</source>
        <translation>打开扫描的会话</translation>
    </message>
    <message>
        <source>Wound area</source>
        <translation>伤口面积</translation>
    </message>
    <message>
        <source>Wound depth</source>
        <translation>伤口深度</translation>
    </message>
    <message>
        <source>Wound volume</source>
        <translation>伤口体积</translation>
    </message>
    <message>
        <source>Visit A</source>
        <translation>就诊 A</translation>
    </message>
    <message>
        <source>Visit B</source>
        <translation>就诊 B</translation>
    </message>
    <message>
        <source>Foot measurements</source>
        <translation>足部测量</translation>
    </message>
    <message>
        <source>Compare visits</source>
        <translation>比较就诊</translation>
    </message>
    <message>
        <source>Records: not connected.</source>
        <translation>记录：未连接。</translation>
    </message>
    <message>
        <source>Records: cannot connect: %1</source>
        <translation>记录：无法连接：%1</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>记录：%1</translation>
    </message>
    <message>
        <source>Records database: %1</source>
        <translation>记录数据库：%1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Add patient</source>
        <translation>添加患者</translation>
    </message>
    <message>
        <source>connect to a records database first (Settings &gt; Preferences)</source>
        <translation>请先连接记录数据库（设置 &gt; 首选项）</translation>
    </message>
    <message>
        <source>give the patient&apos;s identifier and family name</source>
        <translation>请填写患者的标识号和姓</translation>
    </message>
    <message>
        <source>Patient added.</source>
        <translation>已添加患者。</translation>
    </message>
    <message>
        <source>Add visit</source>
        <translation>添加就诊</translation>
    </message>
    <message>
        <source>select a patient first</source>
        <translation>请先选择患者</translation>
    </message>
    <message>
        <source>choose the visit&apos;s date</source>
        <translation>请选择就诊日期</translation>
    </message>
    <message>
        <source>Visit %1 added.</source>
        <translation>已添加第 %1 次就诊。</translation>
    </message>
    <message>
        <source>Add note</source>
        <translation>添加备注</translation>
    </message>
    <message>
        <source>the note is empty</source>
        <translation>备注为空</translation>
    </message>
    <message>
        <source>Note added.</source>
        <translation>已添加备注。</translation>
    </message>
    <message>
        <source>Attach session</source>
        <translation>关联会话</translation>
    </message>
    <message>
        <source>open or save a session first</source>
        <translation>请先打开或保存会话</translation>
    </message>
    <message>
        <source>select the visit the session belongs to</source>
        <translation>请选择该会话所属的就诊</translation>
    </message>
    <message>
        <source>Session attached to the visit.</source>
        <translation>会话已关联到就诊。</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Visit %1</source>
        <translation>第 %1 次就诊</translation>
    </message>
    <message>
        <source>Wound scan</source>
        <translation>伤口扫描</translation>
    </message>
    <message>
        <source>Foot scan</source>
        <translation>足部扫描</translation>
    </message>
    <message numerus="yes">
        <source>%n measurement(s); double-click to open the session</source>
        <translation>
            <numerusform>%n 项测量；双击打开会话</numerusform>
        </translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Visit %1 (%2)</source>
        <translation>第 %1 次就诊（%2）</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>随访</translation>
    </message>
    <message>
        <source>Visit</source>
        <translation>就诊</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Day</source>
        <translation>天</translation>
    </message>
    <message>
        <source>Value [%1]</source>
        <translation>数值 [%1]</translation>
    </message>
    <message>
        <source>From previous [%]</source>
        <translation>相对上次 [%]</translation>
    </message>
    <message>
        <source>From first [%]</source>
        <translation>相对首次 [%]</translation>
    </message>
    <message>
        <source>Measurement</source>
        <translation>测量项</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>侧</translation>
    </message>
    <message>
        <source>Visit %1
%2</source>
        <translation>第 %1 次就诊
%2</translation>
    </message>
    <message>
        <source>Change, last from first [%]</source>
        <translation>变化，末次相对首次 [%]</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Difference B - A</source>
        <translation>差值 B - A</translation>
    </message>
    <message>
        <source>Change [%]</source>
        <translation>变化 [%]</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>the session folder %1 is not there any more; was it moved to another disk?</source>
        <translation>会话文件夹 %1 已不存在；是否被移到了其他磁盘？</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>YYYY-MM-DD</translation>
    </message>
    <message>
        <source>Identifier (MRN)</source>
        <translation>标识号（病历号）</translation>
    </message>
    <message>
        <source>Family name</source>
        <translation>姓</translation>
    </message>
    <message>
        <source>Given name</source>
        <translation>名</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>出生日期</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>性别</translation>
    </message>
    <message>
        <source>Date of the visit</source>
        <translation>就诊日期</translation>
    </message>
    <message>
        <source>Note about the patient:</source>
        <translation>关于患者的备注：</translation>
    </message>
    <message>
        <source>Note about the selected visit:</source>
        <translation>关于所选就诊的备注：</translation>
    </message>
    <message>
        <source>Anatomical site (optional, e.g. left heel):</source>
        <translation>解剖部位（可选，例如左足跟）：</translation>
    </message>
    <message>
        <source>Left foot: %1</source>
        <translation>左脚：%1</translation>
    </message>
    <message>
        <source>Right foot: %1</source>
        <translation>右脚：%1</translation>
    </message>
    <message>
        <source>Records: connecting to %1...</source>
        <translation>记录：正在连接到 %1...</translation>
    </message>
    <message>
        <source>the session was not saved; save it to attach the values on screen</source>
        <translation>会话尚未保存；请保存以关联屏幕上的数值</translation>
    </message>
    <message>
        <source>the session has no measurements yet: run its pipeline (Pipeline &gt; Run) and save the session, then attach it</source>
        <translation>会话尚无测量结果：请运行其流程（流程 &gt; 运行）并保存会话，然后再关联</translation>
    </message>
</context>
<context>
    <name>pedis::app::ReportController</name>
    <message>
        <source>The report has no follow-up plot: %1</source>
        <translation>报告中没有随访图：%1</translation>
    </message>
    <message>
        <source>Report printed to %1</source>
        <translation>报告已打印到 %1</translation>
    </message>
    <message>
        <source>Report sent to the printer %1</source>
        <translation>报告已发送到打印机 %1</translation>
    </message>
    <message>
        <source>Report as PDF</source>
        <translation>导出报告为 PDF</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>报告已写入 %1</translation>
    </message>
    <message>
        <source>Print report</source>
        <translation>打印报告</translation>
    </message>
    <message>
        <source>(the review on screen; it is not saved as a session)</source>
        <translation>（屏幕上的审阅；未保存为会话）</translation>
    </message>
    <message>
        <source>(the review on screen, with its unsaved changes; the session&apos;s files are unchanged until you save)</source>
        <translation>（屏幕上的审阅，含未保存的更改；保存前会话文件保持不变）</translation>
    </message>
    <message>
        <source>Nothing to report yet: open a session or a mesh and run its pipeline (Pipeline &gt; Run).</source>
        <translation>尚无可报告内容：请打开会话或网格并运行其流程（流程 &gt; 运行）。</translation>
    </message>
    <message>
        <source>The session has no results yet: run its pipeline (Pipeline &gt; Run), then make the report.</source>
        <translation>会话尚无结果：请运行其流程（流程 &gt; 运行），然后生成报告。</translation>
    </message>
</context>
<context>
    <name>pedis::app::SessionController</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>恢复未保存的更改？</translation>
    </message>
    <message>
        <source>Pedis found changes autosaved at %1 (UTC) that were never saved, to %2.

Recover them? The saved session stays as it is until you save.</source>
        <translation>Pedis 发现于 %1（UTC）自动保存但从未保存的更改，属于%2。

要恢复吗？在您保存之前，已保存的会话保持不变。</translation>
    </message>
    <message>
        <source>a session never saved</source>
        <translation>一个从未保存的会话</translation>
    </message>
    <message>
        <source>the session in %1</source>
        <translation>%1 中的会话</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>恢复</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>丢弃</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>稍后</translation>
    </message>
    <message>
        <source>An autosave was not read: %1</source>
        <translation>未能读取自动保存：%1</translation>
    </message>
    <message>
        <source>Recovered an autosaved session that was never saved; save it to keep it.</source>
        <translation>已恢复一个从未保存的自动保存会话；请保存以保留它。</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>Recovered the autosaved changes; save the session to keep them.</source>
        <translation>已恢复自动保存的更改；请保存会话以保留它们。</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>已打开会话 %1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <source>Replace session?</source>
        <translation>替换会话？</translation>
    </message>
    <message>
        <source>%1

Replace the session in this folder? This cannot be undone.</source>
        <translation>%1

要替换此文件夹中的会话吗？此操作无法撤销。</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>已保存会话 %1</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>打开会话文件夹</translation>
    </message>
    <message>
        <source>Save session in folder</source>
        <translation>将会话保存到文件夹</translation>
    </message>
    <message>
        <source>The saved landmarks were not read: %1</source>
        <translation>未读取已保存的标志点：%1</translation>
    </message>
    <message>
        <source>Save changes?</source>
        <translation>保存更改吗？</translation>
    </message>
    <message>
        <source>The session in %1 has changes that are not saved. Discard loses them.</source>
        <translation>%1 中的会话有未保存的更改。放弃将丢失这些更改。</translation>
    </message>
    <message>
        <source>The review on screen was never saved. Discard loses it.</source>
        <translation>屏幕上的审阅从未保存。放弃将丢失它。</translation>
    </message>
    <message>
        <source>Unsaved changes discarded.</source>
        <translation>已放弃未保存的更改。</translation>
    </message>
</context>
<context>
    <name>pedis::app::WebcamSource</name>
    <message>
        <source>Webcams through Qt Multimedia (%1 connected)</source>
        <translation>通过 Qt Multimedia 的网络摄像头（已连接 %1 台）</translation>
    </message>
    <message>
        <source>%1 is no longer connected; plug it in and restart the previews</source>
        <translation>%1 已断开；请插入后重新启动预览</translation>
    </message>
    <message>
        <source>%1 was unplugged</source>
        <translation>%1 已被拔出</translation>
    </message>
</context>
<context>
    <name>pedis::app::WoundReviewController</name>
    <message>
        <source>Wound outline: %1</source>
        <translation>伤口轮廓：%1</translation>
    </message>
    <message>
        <source>Exudate score %1</source>
        <translation>渗出评分 %1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 named in wound.json is missing; the automatic outline is shown.</source>
        <translation>wound.json 中指定的编辑后伤口轮廓 %1 不存在；显示自动轮廓。</translation>
    </message>
    <message>
        <source>Wound review unavailable: %1</source>
        <translation>伤口查看不可用：%1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 is not of photo 1&apos;s size; the automatic outline is shown.</source>
        <translation>编辑后的伤口轮廓 %1 与照片 1 尺寸不同；显示自动轮廓。</translation>
    </message>
    <message>
        <source>Measuring the outline...</source>
        <translation>正在测量轮廓...</translation>
    </message>
    <message>
        <source>The wound outline could not be measured: %1</source>
        <translation>无法测量伤口轮廓：%1</translation>
    </message>
    <message>
        <source>Cannot measure this outline: %1</source>
        <translation>无法测量此轮廓：%1</translation>
    </message>
    <message>
        <source>Run the wound pipeline to review a wound.</source>
        <translation>请运行伤口流程以查看伤口。</translation>
    </message>
    <message>
        <source>Length × width</source>
        <translation>长度 × 宽度</translation>
    </message>
    <message>
        <source>Wound length by wound width (see each one&apos;s definition).</source>
        <translation>伤口长度乘以伤口宽度（见各自的定义）。</translation>
    </message>
    <message>
        <source>Length / width</source>
        <translation>长度 / 宽度</translation>
    </message>
    <message>
        <source>Ratio of the wound length to its width (no unit: relative shape).</source>
        <translation>伤口长度与宽度之比（无单位：相对形状）。</translation>
    </message>
    <message>
        <source>Depth / length</source>
        <translation>深度 / 长度</translation>
    </message>
    <message>
        <source>Ratio of the deepest point&apos;s depth to the wound length (no unit).</source>
        <translation>最深点深度与伤口长度之比（无单位）。</translation>
    </message>
    <message>
        <source>Share of the wound&apos;s pixels in photo 1 classified by colour (red granulation, yellow slough, black necrosis, white infection or maceration).</source>
        <translation>照片 1 中按颜色分类的伤口像素比例（红色肉芽，黄色腐肉，黑色坏死，白色感染或浸渍）。</translation>
    </message>
    <message>
        <source>WBP tissue score</source>
        <translation>WBP 组织评分</translation>
    </message>
    <message>
        <source>Wound Bed Preparation tissue score: A 100 % granulation; B 50-100 % granulation with fibrin; C below 50 % granulation with fibrin; D necrosis present.</source>
        <translation>伤口床准备组织评分：A 100% 肉芽；B 50-100% 肉芽伴纤维蛋白；C 低于 50% 肉芽伴纤维蛋白；D 有坏死。</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>渗出评分</translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation>未评估</translation>
    </message>
    <message>
        <source>Entered by the clinician: 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>由临床医生填写：1 已控制，2 部分控制，3 未控制。</translation>
    </message>
    <message>
        <source>Outline %1; measured in %2 s.</source>
        <translation>轮廓%1；测量用时 %2 秒。</translation>
    </message>
    <message>
        <source>edited</source>
        <translation>已编辑</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Automatic measurements; measuring the outline...</source>
        <translation>自动测量；正在测量轮廓...</translation>
    </message>
    <message>
        <source>Depth below skin (mm)</source>
        <translation>皮肤下深度（毫米）</translation>
    </message>
    <message>
        <source>Depth (relative)</source>
        <translation>深度（相对）</translation>
    </message>
    <message>
        <source>cannot create %1; check that you may write there</source>
        <translation>无法创建 %1；请检查是否有写入权限</translation>
    </message>
    <message>
        <source>wound.json was not written: the current outline is not measured (%1).</source>
        <translation>未写入 wound.json：当前轮廓尚未测量（%1）。</translation>
    </message>
    <message>
        <source>still measuring</source>
        <translation>仍在测量</translation>
    </message>
    <message>
        <source>The autosaved wound outline could not be read; the saved outline is shown.</source>
        <translation>无法读取自动保存的伤口轮廓；显示已保存的轮廓。</translation>
    </message>
    <message>
        <source>(autosaved)</source>
        <translation>（自动保存）</translation>
    </message>
    <message>
        <source>The depth colours could not be drawn: %1</source>
        <translation>无法绘制深度颜色：%1</translation>
    </message>
    <message>
        <source>The saved wound review was not read: %1</source>
        <translation>未能读取已保存的伤口审阅：%1</translation>
    </message>
</context>
<context>
    <name>pedis::calibration::CalibrationRun</name>
    <message>
        <source>no line-grid pattern description was given</source>
        <translation>未提供线网格图案的描述</translation>
    </message>
    <message>
        <source>The calibration is still running; wait for it to finish.</source>
        <translation>标定仍在进行；请等待其完成。</translation>
    </message>
    <message>
        <source>%1 is not calibrated; retry this camera before saving.</source>
        <translation>%1 尚未标定；保存前请重试此相机。</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>无法创建文件夹 %1；请检查路径和权限</translation>
    </message>
</context>
<context>
    <name>pedis::core::Pipeline</name>
    <message>
        <source>options changed; needs to run again</source>
        <translation>选项已更改，需要重新运行</translation>
    </message>
    <message>
        <source>not run: input stage &apos;%1&apos; did not finish</source>
        <translation>未运行：输入步骤“%1”未完成</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>waiting for a worker</source>
        <translation>等待工作线程</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>%1 done in %2 s%3</source>
        <translation>%1 已完成，耗时 %2 s%3</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>%1 cancelled</source>
        <translation>%1 已取消</translation>
    </message>
</context>
<context>
    <name>pedis::core::PipelineModel</name>
    <message>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>queued</source>
        <translation>排队中</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Progress (%)</source>
        <translation>进度 (%)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>耗时 (s)</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>消息</translation>
    </message>
</context>
<context>
    <name>pedis::measurement</name>
    <message>
        <source>Foot measurement: the mesh is empty (no triangles), so there is no foot to measure. Load or reconstruct a foot mesh first.</source>
        <translation>足部测量：网格为空（没有三角形），因此没有可测量的足部。请先加载或重建足部网格。</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is in the &apos;%1&apos; frame, but feet are measured in the world frame of the rig (mm, Y up, Z heel to toe, sole on y = 0). Transform the mesh into the world frame first.</source>
        <translation>足部测量：网格位于“%1”坐标系中，但足部需在采集装置的世界坐标系中测量（mm，Y 轴向上，Z 轴由足跟指向足尖，足底位于 y = 0）。请先将网格变换到世界坐标系。</translation>
    </message>
    <message>
        <source>Foot measurement: triangle %1 refers to vertex %2, but the mesh has %3 vertices. The mesh file is corrupt: export it again.</source>
        <translation>足部测量：三角形 %1 引用了顶点 %2，但网格共有 %3 个顶点。网格文件已损坏：请重新导出。</translation>
    </message>
    <message>
        <source>Foot measurement: vertex %1 has a non-finite coordinate (NaN or infinity), so no length can be measured. The reconstruction failed there: clean the mesh or reconstruct it again.</source>
        <translation>足部测量：顶点 %1 的坐标不是有限值（NaN 或无穷大），因此无法测量任何长度。该处重建失败：请清理网格或重新进行重建。</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh does not stand on the platform: its lowest point is at y = %1 mm, expected 0 ± %2 mm. Heights and the sole outline are measured from y = 0: bring the mesh into the world frame of the rig (Y up, sole on y = 0) or move it down onto the platform.</source>
        <translation>足部测量：网格未立于平台上：其最低点位于 y = %1 mm，应为 0 ± %2 mm。高度和足底轮廓均从 y = 0 起测量：请将网格变换到采集装置的世界坐标系（Y 轴向上，足底位于 y = 0），或将其下移到平台上。</translation>
    </message>
    <message>
        <source>Foot measurement: fewer than three mesh points lie below %1 mm, so the sole outline cannot be drawn. Check that the mesh is a foot standing on the platform.</source>
        <translation>足部测量：低于 %1 mm 的网格点少于三个，因此无法绘制足底轮廓。请检查网格是否为立于平台上的足部。</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is %1 mm long, outside the %2-%3 mm of a foot. Check that it holds one foot in millimetres (a mesh in metres needs a scale of 1000), not both feet or other objects, or widen min_foot_length_mm/max_foot_length_mm.</source>
        <translation>足部测量：网格长 %1 mm，超出足部的 %2-%3 mm 范围。请检查网格是否只包含一只足且以毫米为单位（以米为单位的网格需要 1000 倍缩放），而不是双足或其他物体；或放宽 min_foot_length_mm/max_foot_length_mm。</translation>
    </message>
    <message>
        <source>Foot measurement: the foot&apos;s long axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Place or rotate the mesh so that the foot points along +Z (world frame: Y up, Z heel to toe).</source>
        <translation>足部测量：足部长轴与平台的足跟-足尖轴（Z）夹角为 %1 度，超过 %2。请放置或旋转网格，使足部沿 +Z 方向（世界坐标系：Y 轴向上，Z 轴由足跟指向足尖）。</translation>
    </message>
    <message>
        <source>Foot measurement: no sole outline point lies in the ball band (%1-%2 of the foot length). Check ball_from_fraction and ball_to_fraction.</source>
        <translation>足部测量：跖部区段（足长的 %1-%2）内没有足底轮廓点。请检查 ball_from_fraction 和 ball_to_fraction。</translation>
    </message>
    <message>
        <source>Foot measurement: the sole outline has no point on the second toe&apos;s line (%1 of the foot width from the medial border). Check second_toe_fraction.</source>
        <translation>足部测量：足底轮廓在第二趾线上（距内侧缘为足宽的 %1）没有点。请检查 second_toe_fraction。</translation>
    </message>
    <message>
        <source>the foot axis (pternion to second toe) did not settle in %1 iterations; foot length and width may be off by a fraction of a mm</source>
        <translation>足轴（足跟点至第二趾）在 %1 次迭代内未收敛；足长和足宽可能存在不到 1 mm 的偏差</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Rotate the mesh so that the foot points along +Z.</source>
        <translation>足部测量：足轴与平台的足跟-足尖轴（Z）夹角为 %1 度，超过 %2。请旋转网格，使足部沿 +Z 方向。</translation>
    </message>
    <message>
        <source>Foot measurement: the foot is wider near its -Z end (%1 mm) than at the ball (%2 mm), so its heel seems to point towards +Z. Turn the mesh so that the toes point along +Z (world frame: Z heel to toe).</source>
        <translation>足部测量：足部在 -Z 端附近（%1 mm）比跖部（%2 mm）更宽，因此足跟似乎朝向 +Z。请转动网格，使足趾沿 +Z 方向（世界坐标系：Z 轴由足跟指向足尖）。</translation>
    </message>
    <message>
        <source>Foot measurement: instep_rule &apos;%1&apos; is not known: use &apos;transverse&apos; or &apos;p6_p7&apos;.</source>
        <translation>足部测量：未知的 instep_rule“%1”：请使用“transverse”或“p6_p7”。</translation>
    </message>
    <message>
        <source>instep girth: the sole outline is degenerate</source>
        <translation>足背围：足底轮廓退化</translation>
    </message>
    <message>
        <source>instep girth: no plane through the instep point cuts a closed loop; check P6 (and P7) and that the mesh is closed</source>
        <translation>足背围：经过足背点的任何平面都未截得闭合环；请检查 P6（和 P7）以及网格是否封闭</translation>
    </message>
    <message>
        <source>Foot side &apos;%1&apos; is not known: use &apos;left&apos; or &apos;right&apos;.</source>
        <translation>未知的足侧“%1”：请使用“left”或“right”。</translation>
    </message>
    <message>
        <source>Foot measurement: the vertical plane through the foot axis does not meet the top of the foot at %1 (%2 mm from the heel). The mesh has a hole there or is not a whole foot: repair the mesh or adjust the option.</source>
        <translation>足部测量：经过足轴的竖直平面在 %1 处（距足跟 %2 mm）未与足部顶面相交。该处网格有孔洞或不是完整的足部：请修复网格或调整该选项。</translation>
    </message>
    <message>
        <source>the dorsum never gets steeper than %1 degrees (no ankle in the mesh?): P8 for the short heel girth is taken at %2 of the foot length</source>
        <translation>足背坡度始终未超过 %1 度（网格中没有踝部？）：短跟围的 P8 取在足长的 %2 处</translation>
    </message>
    <message>
        <source>the heights do not rise from the metatarsus to the talus (H1 %1, H2 %2, H3 %3 mm): check P5-P7</source>
        <translation>高度未从跖骨向距骨逐渐升高（H1 %1、H2 %2、H3 %3 mm）：请检查 P5-P7</translation>
    </message>
    <message>
        <source>%1 foot: it stands on the %2 half of the platform (centroid x = %3 mm)</source>
        <translation>足（%1）：位于平台的 %2 半侧（质心 x = %3 mm）</translation>
    </message>
    <message>
        <source>%1 foot: it stands across the platform&apos;s centre line (centroid x = %2 mm), so the side was taken from the longest toe, %3 mm to the %4 of the ball&apos;s mid-line</source>
        <translation>足（%1）：跨越平台中线（质心 x = %2 mm），因此根据最长足趾判定足侧，该足趾位于跖部中线 %4 侧 %3 mm 处</translation>
    </message>
    <message>
        <source>Foot measurement: a landmark has a non-finite coordinate. Detect the landmarks again or place them on the mesh.</source>
        <translation>足部测量：某个解剖标志点的坐标不是有限值。请重新检测解剖标志点，或在网格上放置它们。</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is vertical or zero. Detect the landmarks again.</source>
        <translation>足部测量：足轴为竖直方向或长度为零。请重新检测解剖标志点。</translation>
    </message>
    <message>
        <source>%1: the plane cuts no closed loop of the mesh (hole or landmark off the surface); the girth is not measured</source>
        <translation>%1：该平面未截得网格的闭合环（存在孔洞或解剖标志点不在表面上）；未测量该围长</translation>
    </message>
    <message>
        <source>measurements.json: key &apos;%1&apos; is missing or is not %2. Write the file again from the foot measurement, or add the key.</source>
        <translation>measurements.json：键“%1”缺失或不是预期类型（%2）。请根据足部测量结果重新写入该文件，或添加该键。</translation>
    </message>
</context>
<context>
    <name>pedis::measurement::FootMeasurements</name>
    <message>
        <source>%1 foot: L %2 mm, W %3 mm, girths (tape) ball %4, instep %5, short heel %6 mm, heights H1 %7, H2 %8, H3 %9 mm</source>
        <translation>足（%1）：足长 %2 mm，足宽 %3 mm，围长（软尺）跖围 %4、足背围 %5、短跟围 %6 mm，高度 H1 %7、H2 %8、H3 %9 mm</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction</name>
    <message>
        <source>Split into feet: there are no camera clouds; run the depth-to-clouds stage on a capture first.</source>
        <translation>分离双足：没有相机点云；请先对一次采集运行深度转点云步骤。</translation>
    </message>
    <message>
        <source>Split into feet: the cloud of %1 holds a point that is not a number (point %2); check the depth images and the camera calibration.</source>
        <translation>分离双足：%1 的点云包含一个非数值点（第 %2 个点）；请检查深度图像和相机标定。</translation>
    </message>
    <message>
        <source>Split into feet: the camera clouds are empty; check that the cameras see the platform and that the band-pass range suits the rig.</source>
        <translation>分离双足：相机点云为空；请检查相机是否能看到平台，以及带通范围是否适合该采集装置。</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it inside the effective area); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>分离双足：平台上未找到足部（有效区域内平台上方有 %1 个点）；请让受检者站在平台中央。</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot has %2 points (at least %3 needed); ask the subject to stand with both feet on the platform, the left foot on the +X half.</source>
        <translation>分离双足：只找到一只足 - %1足只有 %2 个点（至少需要 %3 个）；请让受检者双足站在平台上，左足位于 +X 半侧。</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch or cross the platform&apos;s mid-line (%1 of %2 points within %3 mm of x = 0); ask the subject to stand with the feet apart, one on each side of the mid-line.</source>
        <translation>分离双足：双足相互接触或越过平台中线（%2 个点中有 %1 个位于 x = 0 的 %3 mm 范围内）；请让受检者双足分开，分别位于中线两侧。</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot reaches outside the %2 mm effective area (%3 of its %4 points); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>分离双足：%1足超出 %2 mm 的有效区域（其 %4 个点中有 %3 个）；请让受检者站在平台中央。</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot has only %2 points (at least %3 needed); check the clouds and their units.</source>
        <translation>分脚：%1脚只有 %2 个点（至少需要 %3 个）；请检查点云及其单位。</translation>
    </message>
    <message>
        <source>Split into feet: no floor found in any view within %1 mm and %2 degrees of the nominal floor y = 0; for clouds without a floor set register.floor=nominal (the floor is then y = 0 as given).</source>
        <translation>分离双脚：在任何视图中距标称地面 y = 0 的 %1 mm 和 %2 度范围内均未找到地面；对于没有地面的点云，请设置 register.floor=nominal（此时地面为给定的 y = 0）。</translation>
    </message>
    <message>
        <source>nominal (y = 0 as given)</source>
        <translation>标称（给定的 y = 0）</translation>
    </message>
    <message>
        <source>no points to match</source>
        <translation>没有可匹配的点</translation>
    </message>
    <message>
        <source>too few points for features at a %1 mm leaf (view %2, model %3)</source>
        <translation>在 %1 mm 网格下特征点过少（视图 %2，模型 %3）</translation>
    </message>
    <message>
        <source>no feature match puts %1 % of the view within %2 mm of the model</source>
        <translation>没有特征匹配能使视图的 %1 % 位于模型 %2 mm 以内</translation>
    </message>
    <message>
        <source>the best feature match moves the view by %1 mm and %2 degrees, beyond the bounds (%3 mm, %4 degrees)</source>
        <translation>最佳特征匹配将视图移动 %1 mm 和 %2 度，超出界限（%3 mm，%4 度）</translation>
    </message>
    <message>
        <source>%1 points within %2 mm of y = 0, at least %3 needed</source>
        <translation>距 y = 0 在 %2 mm 以内的点有 %1 个，至少需要 %3 个</translation>
    </message>
    <message>
        <source>no plane with %1 points within %2 mm (best: %3)</source>
        <translation>没有在 %2 mm 内含 %1 个点的平面（最佳：%3）</translation>
    </message>
    <message>
        <source>degenerate plane</source>
        <translation>退化平面</translation>
    </message>
    <message>
        <source>the best plane (tilt %1 deg, height %2 mm) is outside the tolerance</source>
        <translation>最佳平面（倾斜 %1 度，高度 %2 mm）超出容差</translation>
    </message>
    <message>
        <source>the best plane covers %1 cm2, at least %2 cm2 needed (no floor in view?)</source>
        <translation>最佳平面覆盖 %1 cm2，至少需要 %2 cm2（视图中没有地面？）</translation>
    </message>
    <message>
        <source>no view has a floor</source>
        <translation>没有视图包含地面</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it; %2); ask the subject to stand on the floor in view of the cameras, and check the clouds&apos; units.</source>
        <translation>分离双脚：平台上未找到脚（其上方 %1 个点；%2）；请让受试者站在相机视野内的地面上，并检查点云的单位。</translation>
    </message>
    <message>
        <source>none below the ankle cut</source>
        <translation>踝部裁切以下没有</translation>
    </message>
    <message>
        <source>the feet touch at one place (%1 mm at the sole); split by their legs</source>
        <translation>双脚在一处接触（足底处 %1 mm）；按腿部分开</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch - one cluster on the floor is %1 x %2 mm, too wide for one foot (breadth over length above %3)%4; ask the subject to stand with the feet apart (at least %5 mm between them).</source>
        <translation>分离双脚：双脚相互接触——地面上的一个点簇为 %1 x %2 mm，对一只脚来说过宽（宽长比高于 %3）%4；请让受试者分开双脚（两脚间至少 %5 mm）。</translation>
    </message>
    <message>
        <source>, in contact along %1 mm</source>
        <translation>，接触长度 %1 mm</translation>
    </message>
    <message>
        <source>%1 clusters, %2 standing on the floor, none with a sole outline %3-%4 mm long</source>
        <translation>%1 个点簇，%2 个站在地面上，没有足底轮廓长度为 %3-%4 mm 的</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot is missing (one cluster standing on the floor, %2 mm long, taken for the %3 foot); ask the subject to stand with both feet on the platform, the left foot on the +X half, or set register.feet=left or right for clouds of one foot.</source>
        <translation>分离双脚：仅找到一只脚——缺少%1脚（地面上一个长 %2 mm 的点簇被视为%3脚）；请让受试者双脚站在平台上、左脚位于 +X 半边，或对单脚点云设置 register.feet=left 或 right。</translation>
    </message>
    <message>
        <source>given (feet=%1); anatomy: %2</source>
        <translation>已指定（feet=%1）；解剖：%2</translation>
    </message>
    <message>
        <source>the %1 foot&apos;s anatomy (%2) suggests the other side; kept as given (feet=%1)</source>
        <translation>%1脚的解剖特征（%2）提示为另一侧；按指定保留（feet=%1）</translation>
    </message>
    <message>
        <source>rig convention: the left foot is the one on +X</source>
        <translation>设备约定：左脚位于 +X 侧</translation>
    </message>
    <message>
        <source>anatomy (%1), pair %2</source>
        <translation>解剖（%1），成对 %2</translation>
    </message>
    <message>
        <source>both feet&apos;s anatomy points to the same side; the pair decided</source>
        <translation>双脚的解剖特征指向同一侧；由成对关系决定</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>no points of this foot</source>
        <translation>此脚没有点</translation>
    </message>
    <message>
        <source>only %1 points at the %2 mm voxel grid</source>
        <translation>在 %2 mm 体素网格上仅有 %1 个点</translation>
    </message>
    <message>
        <source>ICP diverged</source>
        <translation>ICP 发散</translation>
    </message>
    <message>
        <source>its best fit moves it by %1 mm and %2 degrees, beyond max_pose_error_mm %3 and max_pose_error_deg %4</source>
        <translation>其最佳拟合将其移动 %1 mm 和 %2 度，超出 max_pose_error_mm %3 和 max_pose_error_deg %4</translation>
    </message>
    <message>
        <source>overlap %1 after ICP, below min_overlap %2</source>
        <translation>ICP 后重叠度 %1，低于 min_overlap %2</translation>
    </message>
    <message>
        <source>rms %1 mm after ICP, above max_rms_mm %2</source>
        <translation>ICP 后 rms %1 mm，高于 max_rms_mm %2</translation>
    </message>
    <message>
        <source>; global step: %1</source>
        <translation>；全局步骤：%1</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views</source>
        <translation>分离前已对齐受试者：%2 个视图中的 %1 个</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views (refused and left out: %3)</source>
        <translation>分离前已对齐受试者：%2 个视图中的 %1 个（被拒绝并排除：%3）</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>%1: no floor found (%2); the view is left out (its floor could not be told from the feet)</source>
        <translation>%1：未找到地面（%2）；该视图被排除（无法将其地面与脚区分）</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::FeetClouds</name>
    <message>
        <source>left foot %1 points, right foot %2 points, ICP rms up to %3 mm</source>
        <translation>左足 %1 个点，右足 %2 个点，ICP 均方根误差最大 %3 mm</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>; views refused (not merged): %1</source>
        <translation>；被拒绝的视图（未合并）：%1</translation>
    </message>
    <message>
        <source>; floor fitted in %1 of %2 views (tilt up to %3 deg, height up to %4 mm)</source>
        <translation>；在 %2 个视图中的 %1 个拟合了地面（倾斜至多 %3 度，高度至多 %4 mm）</translation>
    </message>
    <message>
        <source>; floor y = 0 as given</source>
        <translation>；地面为给定的 y = 0</translation>
    </message>
    <message>
        <source>; %1 foot by %2 (confidence %3)</source>
        <translation>；%1脚依据 %2（置信度 %3）</translation>
    </message>
    <message>
        <source>; subject aligned before the split in %1 of %2 views</source>
        <translation>；分离前已在 %2 个视图中的 %1 个对齐受试者</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::RegisterFeetStage</name>
    <message>
        <source>Split and register the feet (ICP, MLS)</source>
        <translation>分离并配准双足（ICP、MLS）</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed max_correspondence_mm</source>
        <translation>fine_correspondence_mm 不得大于 max_correspondence_mm</translation>
    </message>
    <message>
        <source>mls_radius_mm must be at least twice output_voxel_mm</source>
        <translation>mls_radius_mm 必须至少为 output_voxel_mm 的两倍</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedColourSource</name>
    <message>
        <source>Simulated colour rig (5 cameras, %1 x %2, blue booth)</source>
        <translation>模拟彩色采集装置（5 台相机，%1 x %2，蓝色拍摄舱）</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedLineGridSource</name>
    <message>
        <source>Simulated colour rig (5 cameras) facing the line-grid pattern</source>
        <translation>模拟彩色装置（5 台相机）对准线网格图案</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedRgbdSource</name>
    <message>
        <source>Simulated RGB-D rig (4 x SR300, 640 x 480, 30 fps per camera)</source>
        <translation>模拟 RGB-D 采集装置（4 x SR300，640 x 480，每台相机 30 fps）</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedWoundCamera</name>
    <message>
        <source>Simulated wound camera (leg with an ulcer and a marker)</source>
        <translation>模拟伤口相机（带溃疡和标记的腿部）</translation>
    </message>
    <message>
        <source>Simulated wound camera (printed chessboard)</source>
        <translation>模拟伤口相机（打印的棋盘格）</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CalibrationWizard</name>
    <message>
        <source>Calibrate the RGB-D rig (tower block)</source>
        <translation>标定 RGB-D 装置（塔形标定块）</translation>
    </message>
    <message>
        <source>Calibrate the colour rig (line-grid pattern)</source>
        <translation>标定彩色装置（线网格图案）</translation>
    </message>
    <message>
        <source>Capturing, one camera after another...</source>
        <translation>正在逐台相机采集...</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1：第 %2 帧，共 %3 帧</translation>
    </message>
    <message>
        <source>Every camera is captured and checked: press Next for the results.</source>
        <translation>所有相机均已采集并检查：按“下一步”查看结果。</translation>
    </message>
    <message>
        <source>Capture stopped: %1</source>
        <translation>采集已停止：%1</translation>
    </message>
    <message>
        <source>Place the tower block</source>
        <translation>放置塔形标定块</translation>
    </message>
    <message>
        <source>Place the line-grid pattern</source>
        <translation>放置线网格图案</translation>
    </message>
    <message>
        <source>Stand the tower block in the middle of the platform, one side turned towards each camera, so that every camera sees the five marks of its side. Nobody on the platform; keep the block still during the capture.</source>
        <translation>将塔形标定块立于平台中央，每一面朝向一台相机，使每台相机都能看到其对应面的五个标记。平台上不得有人；采集期间保持标定块静止。</translation>
    </message>
    <message>
        <source>Put the line-grid pattern in the middle of the booth floor, its faces turned towards the cameras as on the picture. Keep the booth lit as for a scan and the pattern still during the capture.</source>
        <translation>将线网格图案放在拍摄间地面中央，各面如图所示朝向相机。保持与扫描时相同的照明，采集期间图案保持静止。</translation>
    </message>
    <message>
        <source>A camera passes when the mean distance of its five marks from the block drawing is at most this (RGB-D document §5.1 reports 0.95 mm)</source>
        <translation>当相机五个标记与标定块图纸的平均距离不超过此值时判为通过（RGB-D 文献 §5.1 报告为 0.95 mm）</translation>
    </message>
    <message>
        <source>A camera passes when its reprojection RMS over the matched intersections is at most this</source>
        <translation>当相机在匹配交点上的重投影 RMS 不超过此值时判为通过</translation>
    </message>
    <message>
        <source>Pass threshold</source>
        <translation>通过阈值</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v / %m 帧</translation>
    </message>
    <message>
        <source>Results per camera</source>
        <translation>各相机结果</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <source>Found</source>
        <translation>检测到</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Retry this camera</source>
        <translation>重试此相机</translation>
    </message>
    <message>
        <source>Capture and check the selected camera again; the others are kept</source>
        <translation>重新采集并检查所选相机；其他相机保持不变</translation>
    </message>
    <message>
        <source>capturing...</source>
        <translation>采集中...</translation>
    </message>
    <message>
        <source>not captured</source>
        <translation>未采集</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>above the threshold</source>
        <translation>超过阈值</translation>
    </message>
    <message>
        <source>Capturing...</source>
        <translation>采集中...</translation>
    </message>
    <message>
        <source>All %1 cameras pass (threshold %2 %3): press Finish to save.</source>
        <translation>全部 %1 台相机通过（阈值 %2 %3）：按“完成”保存。</translation>
    </message>
    <message>
        <source>%1 of %2 cameras pass; retry the others (select one, Retry).</source>
        <translation>%2 台相机中 %1 台通过；请重试其他相机（选择一台，重试）。</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewGrid</name>
    <message>
        <source>connecting</source>
        <translation>连接中</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>传输中</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>no frames for %1 s (disconnected?)</source>
        <translation>%1 秒无图像（已断开？）</translation>
    </message>
    <message>
        <source>%1 fps, %2</source>
        <translation>%1 帧/秒，%2</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewTile</name>
    <message>
        <source>waiting for frames...</source>
        <translation>等待图像...</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CaptureDialog</name>
    <message>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <source>Please stand still on the platform: the cameras capture one after another.</source>
        <translation>请在平台上保持静止：相机将逐台采集。</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v / %m 帧</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1：第 %2 帧，共 %3 帧</translation>
    </message>
    <message>
        <source>The capture stopped.</source>
        <translation>采集已停止。</translation>
    </message>
    <message>
        <source>You may step off the platform.</source>
        <translation>您可以走下平台了。</translation>
    </message>
    <message>
        <source>All frames are taken; saving them and processing continue in the background.</source>
        <translation>所有图像已采集；保存和处理将在后台继续。</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>The frames could not be saved: %1</source>
        <translation>无法保存图像：%1</translation>
    </message>
    <message>
        <source>Saved in %1; processing runs on the workers.</source>
        <translation>已保存在 %1；处理在后台线程中进行。</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardPicture</name>
    <message>
        <source>%1 x %2 inner corners (red), squares %3 mm</source>
        <translation>%1 x %2 个内角点（红色），方格 %3 毫米</translation>
    </message>
    <message>
        <source>10-15 photos: straight and tilted 20-40 degrees, the board near every corner</source>
        <translation>10-15 张照片：正面拍摄并倾斜 20-40 度，棋盘格靠近画面的每个角</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardWizard</name>
    <message>
        <source>Calibrate the wound camera (chessboard)</source>
        <translation>标定伤口相机（棋盘格）</translation>
    </message>
    <message>
        <source>The chessboard</source>
        <translation>棋盘格</translation>
    </message>
    <message>
        <source>Print the chessboard flat (no scaling), measure a square with a ruler and enter the pattern below. Take 10 to 15 photos with the camera and zoom used for the wounds: the whole board in every photo, in focus, seen straight on and tilted 20 to 40 degrees to each side, near the middle and near each corner of the frame. At least %1 photos must show the whole board.</source>
        <translation>将棋盘格平整打印（不缩放），用尺子量一个方格，并在下方输入图案。用拍摄伤口时使用的相机和变焦拍摄 10 到 15 张照片：每张照片都包含整个棋盘格且对焦清晰，正面拍摄并向各侧倾斜 20 到 40 度，分别位于画面中央和靠近每个角的位置。至少 %1 张照片必须显示整个棋盘格。</translation>
    </message>
    <message>
        <source>Inner corners along a row: the squares of a row minus one</source>
        <translation>沿一行的内角点数：一行的方格数减一</translation>
    </message>
    <message>
        <source>Inner corners along a column: the squares of a column minus one</source>
        <translation>沿一列的内角点数：一列的方格数减一</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source>Side of one printed square, measured on the print</source>
        <translation>一个打印方格的边长，在打印件上测量</translation>
    </message>
    <message>
        <source>Inner corners, square side</source>
        <translation>内角点，方格边长</translation>
    </message>
    <message>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <source>The calibration passes when its RMS reprojection error over every corner is at most this (good photos give 0.2-0.5 px)</source>
        <translation>当所有角点的 RMS 重投影误差不超过此值时标定通过（好的照片为 0.2-0.5 像素）</translation>
    </message>
    <message>
        <source>Pass threshold (RMS)</source>
        <translation>通过阈值（RMS）</translation>
    </message>
    <message>
        <source>Wide-angle lens (third radial coefficient k3)</source>
        <translation>广角镜头（第三个径向系数 k3）</translation>
    </message>
    <message>
        <source>Square pixels (fx = fy)</source>
        <translation>方形像素（fx = fy）</translation>
    </message>
    <message>
        <source>Lens model</source>
        <translation>镜头模型</translation>
    </message>
    <message>
        <source>Chessboard photos</source>
        <translation>棋盘格照片</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>照片</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>棋盘格</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>角点</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>添加照片...</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>拍摄</translation>
    </message>
    <message>
        <source>Take the camera&apos;s current frame as a calibration photo</source>
        <translation>将相机的当前画面作为标定照片</translation>
    </message>
    <message>
        <source>Drop</source>
        <translation>舍弃</translation>
    </message>
    <message>
        <source>Leave the selected photo out</source>
        <translation>不使用所选照片</translation>
    </message>
    <message>
        <source>Live view of %1</source>
        <translation>%1 的实时画面</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation>图像 (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation>标定结果</translation>
    </message>
    <message>
        <source>Reprojection error</source>
        <translation>重投影误差</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Drop this photo</source>
        <translation>舍弃此照片</translation>
    </message>
    <message>
        <source>Leave the selected photo out and calibrate again</source>
        <translation>不使用所选照片并重新标定</translation>
    </message>
    <message>
        <source>Retry this photo</source>
        <translation>重拍此照片</translation>
    </message>
    <message>
        <source>Replace the selected photo by a new capture (or another file) and calibrate again</source>
        <translation>用新拍摄的画面（或其他文件）替换所选照片并重新标定</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Save camera file as</source>
        <translation>相机文件另存为</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>相机文件</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>相机 (*.json)</translation>
    </message>
    <message>
        <source>No frame from the camera yet; wait for the live view, then capture.</source>
        <translation>尚未收到相机画面；请等待实时画面出现后再拍摄。</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>无法创建 %1；请选择一个有写入权限的文件夹。</translation>
    </message>
    <message>
        <source>Captured %1</source>
        <translation>已拍摄 %1</translation>
    </message>
    <message>
        <source>Replace the photo</source>
        <translation>替换照片</translation>
    </message>
    <message>
        <source>Looking for the board...</source>
        <translation>正在查找棋盘格...</translation>
    </message>
    <message>
        <source>%1: all %2 inner corners found (sharpness %3)</source>
        <translation>%1：已找到全部 %2 个内角点（清晰度 %3）</translation>
    </message>
    <message>
        <source>%1: board not found: %2</source>
        <translation>%1：未找到棋盘格：%2</translation>
    </message>
    <message>
        <source>detecting...</source>
        <translation>检测中...</translation>
    </message>
    <message>
        <source>found</source>
        <translation>已找到</translation>
    </message>
    <message>
        <source>not found</source>
        <translation>未找到</translation>
    </message>
    <message>
        <source>Looking for the board in %1 photos...</source>
        <translation>正在 %1 张照片中查找棋盘格...</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos: press Next to calibrate.</source>
        <translation>在 %2 张照片中的 %1 张找到棋盘格：按“下一步”进行标定。</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos; at least %3 are needed (10-15 advised).</source>
        <translation>在 %2 张照片中的 %1 张找到棋盘格；至少需要 %3 张（建议 10-15 张）。</translation>
    </message>
    <message>
        <source>not used: board not found</source>
        <translation>未使用：未找到棋盘格</translation>
    </message>
    <message>
        <source>calibrating...</source>
        <translation>标定中...</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>above the threshold: drop or retry</source>
        <translation>超过阈值：舍弃或重拍</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>正在标定...</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>未标定：%1</translation>
    </message>
    <message>
        <source>fx %1 px, fy %2 px, centre (%3, %4) px, k1 %5, k2 %6</source>
        <translation>fx %1 像素，fy %2 像素，中心 (%3, %4) 像素，k1 %5，k2 %6</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: pass (threshold %3 px). %4. Press Finish to save.</source>
        <translation>%2 张照片的 RMS 为 %1 像素：通过（阈值 %3 像素）。%4。按“完成”保存。</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: above the threshold %3 px. Drop or retry the photos with the largest errors.</source>
        <translation>%2 张照片的 RMS 为 %1 像素：超过阈值 %3 像素。请舍弃或重拍误差最大的照片。</translation>
    </message>
    <message>
        <source>%1 already exists. Replace this camera file?</source>
        <translation>%1 已存在。要替换此相机文件吗？</translation>
    </message>
    <message>
        <source>Not saved: %1 is kept. Choose another file name.</source>
        <translation>未保存：%1 保持不变。请选择其他文件名。</translation>
    </message>
    <message>
        <source>cannot create %1; choose a folder you may write to</source>
        <translation>无法创建 %1；请选择一个有写入权限的文件夹</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::DetectionOverlay</name>
    <message>
        <source>no image</source>
        <translation>无图像</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FollowUpChart</name>
    <message>
        <source>days since the first visit</source>
        <translation>距首次就诊的天数</translation>
    </message>
    <message>
        <source>No values recorded for this metric yet.</source>
        <translation>此测量项尚无记录值。</translation>
    </message>
    <message numerus="yes">
        <source>%n visit(s); last: %1 %2 on day %3</source>
        <translation>
            <numerusform>%n 次就诊；最近一次：第 %3 天 %1 %2</numerusform>
        </translation>
    </message>
    <message>
        <source>, %1 % from the first visit</source>
        <translation>，相对首次就诊 %1 %</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks (day %1): %2 % (%3 the %4 % predictor of healing)</source>
        <translation>4 周面积缩小率（第 %1 天）：%2 %（%3 %4 % 的愈合预测阈值）</translation>
    </message>
    <message>
        <source>meets</source>
        <translation>达到</translation>
    </message>
    <message>
        <source>below</source>
        <translation>低于</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks: not available (%1)</source>
        <translation>4 周面积缩小率：不可用（%1）</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FramingGuideView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation>正在等待相机...</translation>
    </message>
    <message>
        <source>wound</source>
        <translation>伤口</translation>
    </message>
    <message>
        <source>marker</source>
        <translation>标记</translation>
    </message>
    <message>
        <source>sharp (%1)</source>
        <translation>清晰（%1）</translation>
    </message>
    <message>
        <source>blurred (%1 &lt; %2)</source>
        <translation>模糊（%1 &lt; %2）</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::MeasurementTable</name>
    <message>
        <source>Measurement</source>
        <translation>测量项</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Double-click a value to type it by hand; Delete resets it to the computed value. Bold on a tinted cell: edited by hand; italic: recomputed from moved landmarks.</source>
        <translation>双击数值可手动输入；按 Delete 恢复为计算值。着色单元格中的粗体：手动编辑；斜体：根据移动后的标志点重新计算。</translation>
    </message>
    <message>
        <source>Reset to automatic</source>
        <translation>恢复为自动值</translation>
    </message>
    <message>
        <source>Edited by hand (computed: %1 %2)</source>
        <translation>手动编辑（计算值：%1 %2）</translation>
    </message>
    <message>
        <source>Recomputed from moved landmarks</source>
        <translation>根据移动后的标志点重新计算</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a positive number of millimetres; type e.g. 231.5.</source>
        <translation>“%1”不是正的毫米数；请输入例如 231.5。</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::OptionsForm</name>
    <message>
        <source>Select a stage in the stage list to change its options.</source>
        <translation>在阶段列表中选择一个阶段以更改其选项。</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>默认值</translation>
    </message>
    <message>
        <source>Put every option of this stage back to its default (not applied until Apply and re-run).</source>
        <translation>将此阶段的所有选项恢复为默认值（点击“应用并重新运行”后才生效）。</translation>
    </message>
    <message>
        <source>Apply and re-run</source>
        <translation>应用并重新运行</translation>
    </message>
    <message>
        <source>Use these options and re-run this stage and the stages after it.</source>
        <translation>使用这些选项并重新运行此阶段及其后续阶段。</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>范围</translation>
    </message>
    <message>
        <source>%1: this stage has no options.</source>
        <translation>%1：此阶段没有选项。</translation>
    </message>
    <message>
        <source>Options of %1</source>
        <translation>%1 的选项</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::PlacementPicture</name>
    <message>
        <source>Top view</source>
        <translation>俯视图</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::SegmentationView</name>
    <message>
        <source>No segmentation yet: the overlays appear when the segmentation stage has run.</source>
        <translation>尚无分割结果：分割步骤运行后将显示叠加图。</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::VtkView</name>
    <message>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Left drag rotates, middle or Shift+left drag pans, wheel or right drag zooms, R fits the view.</source>
        <translation>左键拖动旋转，中键或 Shift+左键拖动平移，滚轮或右键拖动缩放，按 R 键使视图适配模型。</translation>
    </message>
    <message>
        <source>No 3D view: %1</source>
        <translation>无三维视图：%1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundCaptureDialog</name>
    <message>
        <source>Capture wound photos</source>
        <translation>拍摄伤口照片</translation>
    </message>
    <message>
        <source>Put the wound inside the white rectangle and the printed marker inside the yellow box, on the skin beside the wound, 15-30 cm from the lens.</source>
        <translation>将伤口置于白色矩形内，将打印的标记置于黄色框内（贴在伤口旁的皮肤上），距镜头 15-30 厘米。</translation>
    </message>
    <message>
        <source>Start again</source>
        <translation>重新开始</translation>
    </message>
    <message>
        <source>Forget the photos taken and take photo 1 again</source>
        <translation>放弃已拍摄的照片，重新拍摄照片 1</translation>
    </message>
    <message>
        <source>Use these photos</source>
        <translation>使用这些照片</translation>
    </message>
    <message>
        <source>No frame from the camera yet; check that it is connected.</source>
        <translation>尚未收到相机画面；请检查相机是否已连接。</translation>
    </message>
    <message>
        <source>The frame is blurred (sharpness %1 &lt; %2): hold the camera still and let it focus, then take the photo.</source>
        <translation>画面模糊（清晰度 %1 &lt; %2）：请保持相机稳定并等待对焦，然后拍摄。</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>无法创建 %1；请选择一个有写入权限的文件夹。</translation>
    </message>
    <message>
        <source>Take photo 1</source>
        <translation>拍摄照片 1</translation>
    </message>
    <message>
        <source>Take photo 2</source>
        <translation>拍摄照片 2</translation>
    </message>
    <message>
        <source>Sharpness: no frame yet</source>
        <translation>清晰度：尚无画面</translation>
    </message>
    <message>
        <source>Sharpness %1: blurred (below %2); hold still, let the camera focus</source>
        <translation>清晰度 %1：模糊（低于 %2）；请保持稳定，等待相机对焦</translation>
    </message>
    <message>
        <source>Sharpness %1: sharp (threshold %2)</source>
        <translation>清晰度 %1：清晰（阈值 %2）</translation>
    </message>
    <message>
        <source>Frame the wound in the rectangle and the marker in the box, hold still, then take photo 1.</source>
        <translation>将伤口框在矩形内、标记框在方框内，保持稳定，然后拍摄照片 1。</translation>
    </message>
    <message>
        <source>Photo 1 taken. Now move the camera 3-5 cm sideways (10-20 degrees around the wound), keep the wound in the rectangle, and take photo 2.</source>
        <translation>照片 1 已拍摄。现在将相机向侧面移动 3-5 厘米（绕伤口 10-20 度），保持伤口在矩形内，然后拍摄照片 2。</translation>
    </message>
    <message>
        <source>Both photos taken: use them, or start again.</source>
        <translation>两张照片均已拍摄：使用它们，或重新开始。</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImageView</name>
    <message>
        <source>polygon add</source>
        <translation>多边形添加</translation>
    </message>
    <message>
        <source>polygon subtract</source>
        <translation>多边形减去</translation>
    </message>
    <message>
        <source>brush add</source>
        <translation>画笔添加</translation>
    </message>
    <message>
        <source>brush erase</source>
        <translation>画笔擦除</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImportDialog</name>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>导入伤口照片</translation>
    </message>
    <message>
        <source>Two or more photos of the wound, 10-20 degrees apart; the first is the one reviewed.</source>
        <translation>两张或更多伤口照片，相隔 10-20 度；第一张用于查看。</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>添加照片...</translation>
    </message>
    <message>
        <source>Wound photos</source>
        <translation>伤口照片</translation>
    </message>
    <message>
        <source>Images (*.jpg *.jpeg *.png)</source>
        <translation>图像 (*.jpg *.jpeg *.png)</translation>
    </message>
    <message>
        <source>Photos</source>
        <translation>照片</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>相机文件</translation>
    </message>
    <message>
        <source>Chessboard photos (calibrated when the pipeline runs)</source>
        <translation>棋盘格照片（运行流程时标定）</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>相机 (*.json)</translation>
    </message>
    <message>
        <source>Folder of chessboard photos</source>
        <translation>棋盘格照片文件夹</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source>Inner corners along a row and a column, and the side of a square</source>
        <translation>沿一行和一列的内角点数，以及方格边长</translation>
    </message>
    <message>
        <source>Chessboard pattern</source>
        <translation>棋盘格图案</translation>
    </message>
    <message>
        <source>Printed side of the ArUco marker (DICT_4X4_50, id 0) beside the wound; 0: no marker, the measurements are then relative only.</source>
        <translation>伤口旁 ArUco 标记（DICT_4X4_50，id 0）的打印边长；0：无标记，此时测量仅为相对值。</translation>
    </message>
    <message>
        <source>Marker side</source>
        <translation>标记边长</translation>
    </message>
    <message>
        <source>New session folder</source>
        <translation>新会话文件夹</translation>
    </message>
    <message>
        <source>Add two or more photos of the wound.</source>
        <translation>请添加两张或更多伤口照片。</translation>
    </message>
    <message>
        <source>Choose the camera file or the folder of chessboard photos.</source>
        <translation>请选择相机文件或棋盘格照片文件夹。</translation>
    </message>
    <message>
        <source>Choose an empty folder for the new session.</source>
        <translation>请为新会话选择一个空文件夹。</translation>
    </message>
    <message>
        <source>Capture from camera...</source>
        <translation>从相机拍摄...</translation>
    </message>
    <message>
        <source>Take photo 1 and photo 2 with a connected camera, with a framing guide and a sharpness check</source>
        <translation>用已连接的相机拍摄照片 1 和照片 2，带取景框和清晰度检查</translation>
    </message>
    <message>
        <source>Make calibration...</source>
        <translation>制作标定...</translation>
    </message>
    <message>
        <source>Calibrate the camera with the chessboard wizard and use the camera file it saves</source>
        <translation>用棋盘格向导标定相机，并使用其保存的相机文件</translation>
    </message>
    <message>
        <source>date not recorded</source>
        <translation>未记录日期</translation>
    </message>
    <message>
        <source>Calibrated %1, RMS %2 px (%3), %4 x %5 px, %6 photos</source>
        <translation>标定于 %1，RMS %2 像素（%3），%4 x %5 像素，%6 张照片</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>above %1 px</source>
        <translation>超过 %1 像素</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundMeasurementsPanel</name>
    <message>
        <source>Measurement</source>
        <translation>测量项</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Not assessed</source>
        <translation>未评估</translation>
    </message>
    <message>
        <source>1 - under control</source>
        <translation>1 - 已控制</translation>
    </message>
    <message>
        <source>2 - partially controlled</source>
        <translation>2 - 部分控制</translation>
    </message>
    <message>
        <source>3 - out of control</source>
        <translation>3 - 未控制</translation>
    </message>
    <message>
        <source>Exudate score, entered by the clinician (domain.md): 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>渗出评分，由临床医生填写 (domain.md)：1 已控制，2 部分控制，3 未控制。</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>渗出评分</translation>
    </message>
    <message>
        <source>Relative only: no scale source (no marker of known size seen), so no mm, cm² or cm³. %1</source>
        <translation>仅相对值：没有尺度来源（未看到已知尺寸的标记），因此不给出毫米、平方厘米或立方厘米。%1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundReviewPanel</name>
    <message>
        <source>View</source>
        <translation>查看</translation>
    </message>
    <message>
        <source>No editing (V)</source>
        <translation>不编辑 (V)</translation>
    </message>
    <message>
        <source>Brush +</source>
        <translation>画笔 +</translation>
    </message>
    <message>
        <source>Brush: paint to add to the wound (B)</source>
        <translation>画笔：涂抹以加入伤口 (B)</translation>
    </message>
    <message>
        <source>Brush -</source>
        <translation>画笔 -</translation>
    </message>
    <message>
        <source>Brush: paint to erase from the wound (E)</source>
        <translation>画笔：涂抹以从伤口中擦除 (E)</translation>
    </message>
    <message>
        <source>Polygon +</source>
        <translation>多边形 +</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to add it (P)</source>
        <translation>多边形：依次点击顶点，再次点击第一个顶点（或双击、回车）以加入 (P)</translation>
    </message>
    <message>
        <source>Polygon -</source>
        <translation>多边形 -</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to subtract it (Shift+P)</source>
        <translation>多边形：依次点击顶点，再次点击第一个顶点（或双击、回车）以减去 (Shift+P)</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>半径</translation>
    </message>
    <message>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <source>Brush radius in photo pixels</source>
        <translation>画笔半径（照片像素）</translation>
    </message>
    <message>
        <source>Outline</source>
        <translation>轮廓</translation>
    </message>
    <message>
        <source>Tissue map</source>
        <translation>组织图</translation>
    </message>
    <message>
        <source>3D: texture</source>
        <translation>3D：纹理</translation>
    </message>
    <message>
        <source>3D: depth map</source>
        <translation>3D：深度图</translation>
    </message>
    <message>
        <source>3D: boundary</source>
        <translation>3D：边界</translation>
    </message>
</context>
</TS>
