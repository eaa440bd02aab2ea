/* Register maps of the parts the firmware talks to, shared by the drivers and by the device fakes
 * (host tests, simavr image) so both sides agree on one map. Values are from the parts' datasheets;
 * the side-wall camera's map is an assumption (YS8008B-like optical-flow chip, docs/firmware.md). */
#ifndef WF_DEVICES_H
#define WF_DEVICES_H

/* --- side-wall camera (I2C) --- */
/** First of the burst registers DELTA_X, DELTA_Y, SQUAL read each sample. */
#define WF_CAM_REG_DELTA_X 0x03u
/** Bytes in the camera burst: dx, dy (int8 counts since last read, cleared on read), squal. */
#define WF_CAM_BURST_BYTES 3u
/** Default I2C address of camera 0; camera k answers at this + k. */
#define WF_CAM_ADDR_BASE 0x20u

/* --- MPU-9250 (SPI), AK8963 read through its I2C master into EXT_SENS_DATA --- */
#define WF_MPU_READ 0x80u             /**< SPI read bit on the register address */
#define WF_MPU_REG_ACCEL_XOUT_H 0x3Bu /**< start of accel(6) temp(2) gyro(6) ext-sens(7) */
#define WF_MPU_REG_WHO_AM_I 0x75u
#define WF_MPU_WHO_AM_I 0x71u
#define WF_MPU_REG_PWR_MGMT_1 0x6Bu
#define WF_MPU_REG_USER_CTRL 0x6Au
#define WF_MPU_REG_I2C_MST_CTRL 0x24u
#define WF_MPU_REG_I2C_SLV0_ADDR 0x25u
#define WF_MPU_REG_I2C_SLV0_REG 0x26u
#define WF_MPU_REG_I2C_SLV0_CTRL 0x27u
#define WF_MPU_REG_I2C_SLV0_DO 0x63u
/** Bytes of one IMU burst from ACCEL_XOUT_H: accel 6, temperature 2, gyro 6, AK8963 HXL..ST2 7. */
#define WF_MPU_BURST_BYTES 21u
#define WF_AK8963_ADDR 0x0Cu
#define WF_AK8963_REG_HXL 0x03u
#define WF_AK8963_REG_CNTL1 0x0Au
#define WF_AK8963_CNTL1_16BIT_100HZ 0x16u

/* --- TCA9548A I2C multiplexer --- */
/** Default 7-bit address (A2..A0 low); its one register is the channel bit mask. */
#define WF_MUX_ADDR 0x70u
/** Channels of the multiplexer. */
#define WF_MUX_CHANNELS 8u

/* --- LIS3MDL magnetometer (I2C) --- */
#define WF_LIS3MDL_ADDR_LOW 0x1Cu  /**< SA1 low */
#define WF_LIS3MDL_ADDR_HIGH 0x1Eu /**< SA1 high */
#define WF_LIS3MDL_AUTO_INC 0x80u  /**< sub-address bit for multi-byte access */
#define WF_LIS3MDL_REG_WHO_AM_I 0x0Fu
#define WF_LIS3MDL_WHO_AM_I 0x3Du
#define WF_LIS3MDL_REG_CTRL1 0x20u
#define WF_LIS3MDL_REG_OUT_X_L 0x28u
/** CTRL_REG1..4: XY ultra-high-performance, 80 Hz; +-16 gauss (1.6 mT); continuous; Z UHP. */
#define WF_LIS3MDL_CTRL1 0x7Cu
#define WF_LIS3MDL_CTRL2 0x60u
#define WF_LIS3MDL_CTRL3 0x00u
#define WF_LIS3MDL_CTRL4 0x0Cu
/** Sensitivity at +-16 gauss: 1711 LSB per gauss (1 gauss = 1e-4 T). */
#define WF_LIS3MDL_LSB_PER_GAUSS_16 1711

#endif
